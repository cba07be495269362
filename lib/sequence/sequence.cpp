#include "sequence/sequence.hpp"

#include "backend/backend.hpp"
#include "core/atomic_file.hpp"
#include "core/quiet_stderr.hpp"
#include "output/output_format.hpp"
#include "core/parallel.hpp"
#include "core/timing.hpp"
#include "params/param_table.hpp"
#include "relight/model_frame.hpp"
#include "relight/relight.hpp"
#include "relight/room_outputs.hpp"
#include "segment/segment.hpp"
#include "sequence/day_summary.hpp"
#include "sequence/frame_plan.hpp"
#include "sequence/resume.hpp"
#include "sequence/writer_pool.hpp"

#include <cctype>
#include <map>
#include <memory>
#include <set>

namespace vitrail {
namespace {

// A side output's first frame's path ("" when it is not asked for).
std::string first_frame_path(const std::string& pattern) {
  return pattern.empty() ? pattern : expand_frame_template(pattern, 0);
}

// Everything about a sequence that its options decide, checked before any input is read.
struct SequencePlan {
  std::vector<PlannedFrame> frames; // the whole day
  Shard shard;
  std::vector<const PlannedFrame*> mine; // this shard's frames (into `frames`: see mine_of)
  WriteOptions write;
  bool segmented = false; // the input was a photo, segmented for this run
};

Result<SequencePlan> plan_sequence(const Params& params, const std::string& out_pattern) {
  SequencePlan plan;
  auto frames = plan_frames(params, out_pattern);
  if (!frames) return frames.error();
  plan.frames = std::move(*frames);
  auto shard = parse_shard(params.sequence.shard);
  if (!shard) return shard.error();
  plan.shard = *shard;
  auto w = output_options(params, plan.frames.front().path, true);
  if (!w) return w.error();
  plan.write = std::move(*w);
  if (!params.sequence.contact_sheet.empty()) VT_TRY(check_contact_sheet_path(params.sequence.contact_sheet));
  if (!params.sequence.video.empty()) VT_TRY(check_video_path(params.sequence.video));
  for (const auto& [option, pattern] : {std::pair{"--floor", &params.room.floor}, std::pair{"--scene", &params.room.scene}}) {
    if (pattern->empty()) continue;
    if (Status t = check_frame_template(*pattern); !t.ok()) return Error::usage(option, t.error().message);
  }
  VT_TRY(check_room_paths(params, first_frame_path(params.room.floor), first_frame_path(params.room.scene),
                          first_frame_path(out_pattern), true));
  if (params.model.model == "physical" && params.sequence.sun_color == "off" && params.light.spectrum == "sun")
    return Error::usage("--light-spectrum", "sun follows the sun's elevation, which --sun-color off turns off; "
                                            "choose a fixed spectrum");
  return plan;
}

// This shard's frames, pointing into plan.frames (made once the plan has its final place).
void select_shard(SequencePlan& plan) {
  plan.mine.clear();
  for (const auto& f : plan.frames)
    if (f.index % plan.shard.n == plan.shard.k) plan.mine.push_back(&f);
}

// What every frame shares, made once per map: the prepared map on its back end, the room's
// side-output formats, the resume key, and the metadata that does not change from frame to
// frame.
struct SequenceSetup {
  MapSettings settings;
  FrameGeometry geom{};
  std::unique_ptr<PreparedMap> prepared; // the back end holds its address
  bool sun_spectrum = false; // the physical model under the sun's spectrum at each elevation
  BackendChoice choice;
  std::string base_key;
  bool segmented = false; // as SequencePlan's: whether segmentation options are recorded
  std::vector<std::pair<const std::string*, OutputFormat>> room_outputs; // --floor, --scene
  double setup_ms = 0;
};

Result<SequenceSetup> set_up(const MapSource& map, const Params& params, const OutputFormat& frames_format,
                             const Log& log) {
  const auto t0 = Clock::now();
  SequenceSetup s;
  const int threads = static_cast<int>(params.run.threads);
  s.settings = resolve_map_settings(params, map);
  s.geom = {map.width(), map.height(), s.settings.window_width_m,
            s.settings.window_width_m * map.height() / map.width()};
  VT_TRY(check_room_outputs(params, first_frame_path(params.room.floor), first_frame_path(params.room.scene),
                            s.geom.width_m, s.geom.height_m));
  for (const std::string* pattern : {&params.room.floor, &params.room.scene}) {
    if (pattern->empty()) continue;
    auto format = room_output_format(params, first_frame_path(*pattern)); // every frame's has its extension
    if (!format) return format.error();
    s.room_outputs.emplace_back(pattern, *format);
  }
  auto prepared = prepare_for_model(params, map, s.settings.ref_thickness_mm, s.settings.window_width_m, threads);
  if (!prepared) return prepared.error();
  s.prepared = std::make_unique<PreparedMap>(std::move(*prepared));
  s.sun_spectrum = s.prepared->model == ModelKind::physical && params.sequence.sun_color != "off";
  if (s.sun_spectrum && !params.light.spectrum.empty() && params.light.spectrum != "d65" &&
      params.light.spectrum != "sun")
    log.warn("--light-spectrum " + params.light.spectrum +
             " is not used: a sequence is lit by the sun's spectrum (--sun-color off keeps a fixed one)");
  auto choice = select_backend(params.run.backend, threads, log);
  if (!choice) return choice.error();
  s.choice = std::move(*choice);
  VT_TRY(s.choice.backend->load(*s.prepared));
  s.base_key = sequence_base_key(params, map, frames_format);
  s.setup_ms = ms_since(t0);
  return s;
}

// The frame's light: the direct sun's direction, colour and strength (nothing when it cannot
// reach the outer face: below the horizon, or behind the window; such frames are rendered,
// honestly dark), and the sky behind the window, which brightens from civil twilight to full
// day whatever side the sun is on (a north window is lit by the sky all day).
Params frame_params(const Params& params, const PlannedFrame& f, bool sun_spectrum) {
  Params p = params;
  p.light.pos.reset();
  p.light.dir = f.light_dir;
  const double k = f.lit ? 1.0 : 0.0;
  // The physical model takes the sun's colour and strength from its spectrum instead.
  const Vec3 sun = sun_spectrum ? Vec3{1, 1, 1} : f.light.color;
  p.light.color = {params.light.color.x * sun.x * k, params.light.color.y * sun.y * k,
                   params.light.color.z * sun.z * k};
  const double day = daylight_fraction(f.sun.apparent_elevation_deg);
  p.light.sky = {params.light.sky.x * day, params.light.sky.y * day, params.light.sky.z * day};
  return p;
}

Result<ModelFrame> frame_model(const Params& p, const SequenceSetup& s, const PlannedFrame& f,
                               const Params& params) {
  if (!s.sun_spectrum) return make_model_frame(p, s.geom);
  return make_model_frame(p, s.geom, spectral::sun_spectrum_at(f.sun.apparent_elevation_deg, params.sequence.turbidity));
}

// One frame, rendered (with its floor and scene) and ready for a writer.
Result<WriteJob> render_frame(SequenceSetup& s, const PlannedFrame& f, const Params& params,
                              const std::string& input_name, double& render_ms) {
  const Params p = frame_params(params, f, s.sun_spectrum);
  auto model_frame = frame_model(p, s, f, params);
  if (!model_frame) return model_frame.error();
  Backend& backend = *s.choice.backend;
  WriteJob job;
  job.frame = &f;
  job.started = Clock::now();
  VT_TRY(render_model(backend, *model_frame, job.image));
  if (wants_room(params)) {
    auto room = render_room(p, *s.prepared, *model_frame, backend, static_cast<int>(params.run.threads));
    if (!room) return room.error();
    for (const auto& [pattern, format] : s.room_outputs) {
      LinearRGB& img = pattern == &params.room.floor ? room->floor : room->scene;
      job.extras.push_back({expand_frame_template(*pattern, f.index), format, std::move(img)});
    }
  }
  render_ms += ms_since(job.started);
  Json info = frame_json(model_frame->frame);
  info.set("ref_thickness_mm", s.settings.ref_thickness_mm);
  const Json model_info = model_json(*model_frame, params);
  for (const auto& [key, v] : model_info.members()) info.set(key, v);
  if (s.sun_spectrum) info.set("light_spectrum", "sun");
  info.set("sun", planned_frame_json(f));
  const std::string key = frame_key(s.base_key, f);
  info.set("frame_key", key);
  job.metadata = output_metadata("sequence", backend.name(), params, cmd_sequence, info, input_name, s.segmented);
  job.metadata.emplace_back("vitrail:frame_key", key);
  job.metadata.emplace_back("vitrail:time", format_local_time(f.time));
  return job;
}

// --json's frame lines, in frame order whatever order the writers finish in (a frame's line
// is printed once it and every frame before it are done), and the progress bar.
class OrderedReport {
public:
  OrderedReport(const std::vector<const PlannedFrame*>& mine, const std::vector<bool>& skip, int to_render,
                const Log& log, const std::function<void(const Json&)>& emit)
      : mine_(mine), skip_(skip), to_render_(to_render), log_(log), emit_(emit) {}

  void update(WriterPool& pool, bool final_flush) {
    for (auto& [index, ms] : pool.take_done()) {
      finished_[index] = ms;
      ++written_;
    }
    while (next_ < mine_.size()) {
      const PlannedFrame& f = *mine_[next_];
      Json j = planned_frame_json(f);
      j.set("path", f.path);
      if (skip_[f.index]) {
        j.set("skipped", true);
      } else {
        auto it = finished_.find(f.index);
        if (it == finished_.end()) break;
        j.set("skipped", false);
        j.set("ms", it->second);
      }
      if (emit_) emit_(j);
      ++next_;
    }
    log_.progress(written_, to_render_, final_flush);
  }
  int written() const { return written_; }

private:
  const std::vector<const PlannedFrame*>& mine_;
  const std::vector<bool>& skip_;
  int to_render_;
  const Log& log_;
  const std::function<void(const Json&)>& emit_;
  std::map<int, double> finished_; // index -> ms
  std::size_t next_ = 0;
  int written_ = 0;
};

Result<Json> run_planned(SequencePlan& plan, const MapSource& map, const std::string& input_name,
                         const Params& params, const Log& log, const std::function<void(const Json&)>& emit) {
  const auto t_start = Clock::now();
  select_shard(plan);
  auto setup = set_up(map, params, plan.write.format, log);
  if (!setup) return setup.error();
  SequenceSetup& s = *setup;
  s.segmented = plan.segmented;
  Backend& backend = *s.choice.backend;
  // Everything is checked and the input read: now the templates' folders are made (once per
  // folder: the frame number may be in a folder's name).
  {
    std::set<std::string> made;
    for (const PlannedFrame* f : plan.mine)
      for (const std::string* pattern : {&f->path, &params.room.floor, &params.room.scene}) {
        if (pattern->empty()) continue;
        const std::string path = pattern == &f->path ? f->path : expand_frame_template(*pattern, f->index);
        const auto slash = path.find_last_of('/');
        if (slash == std::string::npos || !made.insert(path.substr(0, slash)).second) continue;
        VT_TRY(make_output_folders(path));
      }
  }

  // Which frames are already done (--resume): same key in their metadata.
  std::vector<bool> skip(plan.frames.size(), false);
  int skipped = 0;
  if (params.sequence.resume)
    for (const PlannedFrame* f : plan.mine)
      if (frame_is_complete(f->path, frame_key(s.base_key, *f))) skip[f->index] = true, ++skipped;
  const int to_render = static_cast<int>(plan.mine.size()) - skipped;
  if (plan.mine.empty())
    log.note("sequence: --shard " + params.sequence.shard + ": none of the " + std::to_string(plan.frames.size()) +
             " frames falls to this shard; nothing to do");
  log.note("sequence: " + std::to_string(plan.frames.size()) + " frames" +
           (plan.shard.n > 1 ? ", shard " + params.sequence.shard + " has " + std::to_string(plan.mine.size()) : "") +
           (skipped ? ", " + std::to_string(skipped) + " already complete" : "") + ", rendering " +
           std::to_string(to_render) + " on " + backend.description());

  const int jobs = params.sequence.jobs > 0 ? static_cast<int>(params.sequence.jobs)
                                            : resolve_threads(static_cast<int>(params.run.threads));
  // Ctrl-C (or a batch system's SIGTERM) midway: the frames written so far are complete, and
  // --resume goes on from them.
  if (log.info)
    set_interrupt_hint(std::string("vitrail: interrupted: the frames already written are complete; run the same "
                                   "command ") +
                           (params.sequence.resume ? "again (it has --resume)" : "with --resume") +
                           " to render only the rest",
                       ::fileno(user_stderr()));
  struct ClearHint {
    ~ClearHint() { set_interrupt_hint("", -1); }
  } clear_hint;
  WriterPool pool(jobs, static_cast<std::size_t>(jobs), plan.write);
  OrderedReport report(plan.mine, skip, to_render, log, emit);
  double render_ms = 0;
  std::optional<Error> failure;
  for (const PlannedFrame* f : plan.mine) {
    if (skip[f->index]) continue;
    auto job = render_frame(s, *f, params, input_name, render_ms);
    if (!job) {
      failure = job.error();
      break;
    }
    if (!pool.push(std::move(*job))) break;
    report.update(pool, false);
  }
  pool.finish();
  report.update(pool, true);
  if (!failure) failure = pool.error();
  if (failure) {
    const int written = report.written();
    if (written > 0)
      log.note(std::to_string(written) + " frame" + (written == 1 ? "" : "s") +
               " were written before the failure; once it is fixed, the same command with --resume renders only "
               "the rest");
    return *failure;
  }

  Json summary = Json::object();
  summary.set("type", "sequence");
  summary.set("input", input_name);
  summary.set("frames", static_cast<long long>(plan.frames.size()));
  summary.set("shard", plan.shard.n > 1 ? Json(params.sequence.shard) : Json());
  summary.set("rendered", to_render);
  summary.set("skipped", skipped);
  summary.set("backend", backend.name());
  if (!s.choice.note.empty()) summary.set("backend_note", s.choice.note);
  Json timings = Json::object();
  timings.set("setup_ms", s.setup_ms);
  timings.set("render_ms", render_ms);
  const double frames_ms = ms_since(t_start);
  timings.set("frames_ms", frames_ms);
  timings.set("per_frame_ms", to_render ? frames_ms / to_render : 0.0);
  // The day's summaries are timed too (issue 22, item 6): they read every frame back.
  if (!params.sequence.contact_sheet.empty()) {
    const auto t0 = Clock::now();
    VT_TRY(write_contact_sheet(plan.frames, params.sequence.contact_sheet, params, log));
    timings.set("contact_sheet_ms", ms_since(t0));
    summary.set("contact_sheet", params.sequence.contact_sheet);
  }
  if (!params.sequence.video.empty()) {
    const auto t0 = Clock::now();
    VT_TRY(write_video(plan.frames, params.sequence.video, params.sequence.fps, log));
    timings.set("video_ms", ms_since(t0));
    summary.set("video", params.sequence.video);
  }
  timings.set("total_ms", ms_since(t_start));
  summary.set("timings", timings);
  summary.set("params", params_json(params, cmd_sequence, plan.segmented));
  return summary;
}

Result<Json> sequence_file_unguarded(const std::string& input, const std::string& out_pattern,
                                     const Params& params, const Log& log,
                                     const std::function<void(const Json&)>& emit) {
  auto plan = plan_sequence(params, out_pattern); // before reading anything
  if (!plan) return plan.error();
  if (sequence_input_is_map(input, params)) {
    auto map = read_map_source(input, map_read_options(params));
    if (!map) return map.error();
    for (const auto& w : map->warnings) log.warn(input + ": " + w);
    return run_planned(*plan, *map, input, params, log, emit);
  }
  // A photo: segmented once, then the day is lit over that one map.
  VT_TRY(check_save_map(params.segment.save_map));
  // The day's --json reports no cartoon, so none is made (--json alone would make one).
  Params for_segment = glass_for_the_model(params);
  for_segment.run.json = false;
  auto seg = segment_photo_file(input, for_segment, log, false);
  if (!seg) return seg.error();
  if (!params.segment.save_map.empty()) {
    const MapSettings s = resolve_map_settings(params, seg->map);
    VT_TRY(write_map_source(seg->map, params.segment.save_map, s.ref_thickness_mm, s.window_width_m, {}));
  }
  plan->segmented = true;
  return run_planned(*plan, seg->map, input, params, log, emit);
}

} // namespace

Status check_sequence(const Params& params, const std::string& out_pattern) {
  auto plan = plan_sequence(params, out_pattern);
  if (!plan) return plan.error();
  return {};
}

Result<Json> run_sequence(const MapSource& map, const std::string& input_name, const std::string& out_pattern,
                          const Params& params, const Log& log, const std::function<void(const Json&)>& emit) {
  auto plan = plan_sequence(params, out_pattern);
  if (!plan) return plan.error();
  return run_planned(*plan, map, input_name, params, log, emit);
}

bool sequence_input_is_map(const std::string& input, const Params& params) {
  std::string ext;
  const auto dot = input.find_last_of('.');
  if (dot != std::string::npos && input.find('/', dot) == std::string::npos) ext = input.substr(dot);
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".exr" || params.map.lead_threshold.has_value();
}

Result<Json> sequence_file(const std::string& input, const std::string& out_pattern, const Params& params,
                           const Log& log, const std::function<void(const Json&)>& emit) {
  return without_exceptions(input, [&] { return sequence_file_unguarded(input, out_pattern, params, log, emit); });
}

} // namespace vitrail
