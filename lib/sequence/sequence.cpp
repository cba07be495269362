#include "sequence/sequence.hpp"

#include "backend/backend.hpp"
#include "core/atomic_file.hpp"
#include "core/parallel.hpp"
#include "core/version.hpp"
#include "params/param_table.hpp"
#include "relight/model_frame.hpp"
#include "relight/relight.hpp"
#include "relight/room_outputs.hpp"
#include "sequence/day_summary.hpp"
#include "sequence/frame_plan.hpp"
#include "sequence/resume.hpp"
#include "segment/segment.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <map>
#include <mutex>
#include <thread>

namespace vitrail {
namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// A frame's other outputs (--floor, --scene), written and committed with it.
struct ExtraImage {
  std::string path;
  OutputFormat format; // from the path's own extension (room_output_format)
  LinearRGB image;
};

struct WriteJob {
  LinearRGB image;
  std::vector<ExtraImage> extras;
  const PlannedFrame* frame = nullptr;
  Attributes metadata;
  Clock::time_point started;
};

// A bounded queue of frames waiting to be encoded and written, drained by writer threads.
// Results come back in completion order; the caller re-orders them for --json.
class WriterPool {
public:
  WriterPool(int workers, std::size_t capacity, WriteOptions options)
      : capacity_(capacity), options_(std::move(options)) {
    for (int k = 0; k < workers; ++k) threads_.emplace_back([this] { loop(); });
  }
  ~WriterPool() { finish(); }

  // Blocks while the queue is full.  Returns false once a write has failed.
  bool push(WriteJob job) {
    std::unique_lock<std::mutex> lock(m_);
    space_.wait(lock, [&] { return queue_.size() < capacity_ || failed_; });
    if (failed_) return false;
    queue_.push_back(std::move(job));
    work_.notify_one();
    return true;
  }

  void finish() {
    {
      std::lock_guard<std::mutex> lock(m_);
      closing_ = true;
    }
    work_.notify_all();
    for (auto& t : threads_)
      if (t.joinable()) t.join();
  }

  // Frames written since the last call (index -> milliseconds from render start to file).
  std::vector<std::pair<int, double>> take_done() {
    std::lock_guard<std::mutex> lock(m_);
    std::vector<std::pair<int, double>> out;
    out.swap(done_);
    return out;
  }
  std::optional<Error> error() {
    std::lock_guard<std::mutex> lock(m_);
    return error_;
  }
  void wait_progress() {
    std::unique_lock<std::mutex> lock(m_);
    progress_.wait_for(lock, std::chrono::milliseconds(200), [&] { return !done_.empty() || failed_; });
  }

private:
  void loop() {
    for (;;) {
      WriteJob job;
      {
        std::unique_lock<std::mutex> lock(m_);
        work_.wait(lock, [&] { return !queue_.empty() || closing_; });
        if (queue_.empty()) return;
        job = std::move(queue_.front());
        queue_.pop_front();
        space_.notify_one();
      }
      WriteOptions o = options_;
      o.metadata = std::move(job.metadata);
      o.encode.threads = 1; // each writer is one thread; several frames are written at once
      // The floor and scene first, then the frame, all renamed into place at the end, the
      // frame last: a frame that --resume finds complete has its floor and scene too.
      PendingFiles pending;
      Status s;
      for (const ExtraImage& e : job.extras) {
        WriteOptions eo = o;
        eo.format = e.format;
        eo.defer_commit = &pending;
        s = write_output(e.image, e.path, eo);
        if (!s.ok()) break;
      }
      if (s.ok()) {
        if (!job.extras.empty()) o.defer_commit = &pending;
        s = write_output(job.image, job.frame->path, o);
      }
      if (s.ok()) s = commit_all(pending);
      std::lock_guard<std::mutex> lock(m_);
      if (!s.ok()) {
        if (!error_) error_ = s.error();
        failed_ = true;
        space_.notify_all();
      } else {
        done_.emplace_back(job.frame->index, ms_since(job.started));
      }
      progress_.notify_all();
    }
  }

  std::size_t capacity_;
  WriteOptions options_;
  std::mutex m_;
  std::condition_variable work_, space_, progress_;
  std::deque<WriteJob> queue_;
  std::vector<std::pair<int, double>> done_;
  std::optional<Error> error_;
  bool failed_ = false, closing_ = false;
  std::vector<std::thread> threads_;
};

} // namespace

Status check_sequence(const Params& params, const std::string& out_pattern) {
  auto plan = plan_frames(params, out_pattern);
  if (!plan) return plan.error();
  auto shard = parse_shard(params.sequence.shard);
  if (!shard) return shard.error();
  auto w = output_options(params, plan->front().path);
  if (!w) return w.error();
  if (!params.sequence.contact_sheet.empty()) VT_TRY(check_contact_sheet_path(params.sequence.contact_sheet));
  if (!params.sequence.video.empty()) VT_TRY(check_video_path(params.sequence.video));
  for (const auto& [option, pattern] : {std::pair{"--floor", &params.room.floor}, std::pair{"--scene", &params.room.scene}}) {
    if (pattern->empty()) continue;
    if (Status t = check_frame_template(*pattern); !t.ok()) return Error::usage(option, t.error().message);
  }
  auto first = [](const std::string& pattern) { return pattern.empty() ? pattern : expand_frame_template(pattern, 0); };
  VT_TRY(check_room_paths(params, first(params.room.floor), first(params.room.scene), first(out_pattern)));
  if (params.model.model == "physical" && params.sequence.sun_color == "off" && params.light.spectrum == "sun")
    return Error::usage("--light-spectrum", "sun follows the sun's elevation, which --sun-color off turns off; "
                                            "choose a fixed spectrum");
  return {};
}

Result<Json> run_sequence(const MapSource& map, const std::string& input_name, const std::string& out_pattern,
                          const Params& params, const Log& log, const std::function<void(const Json&)>& emit) {
  VT_TRY(check_sequence(params, out_pattern));
  auto planned = plan_frames(params, out_pattern);
  if (!planned) return planned.error();
  const std::vector<PlannedFrame>& all = *planned;
  const Shard shard = *parse_shard(params.sequence.shard);
  std::vector<const PlannedFrame*> mine;
  for (const auto& f : all)
    if (f.index % shard.n == shard.k) mine.push_back(&f);

  const int threads = static_cast<int>(params.run.threads);
  auto wopt = output_options(params, all.front().path);
  if (!wopt) return wopt.error();

  const auto t_start = Clock::now();
  const MapSettings settings = resolve_map_settings(params, map);
  const FrameGeometry geom{map.width(), map.height(), settings.window_width_m,
                           settings.window_width_m * map.height() / map.width()};
  VT_TRY(check_room_outputs(params, params.room.floor.empty() ? "" : expand_frame_template(params.room.floor, 0),
                            params.room.scene.empty() ? "" : expand_frame_template(params.room.scene, 0),
                            geom.width_m, geom.height_m));
  auto prepared_or = prepare_for_model(params, map, settings.ref_thickness_mm, settings.window_width_m, threads);
  if (!prepared_or) return prepared_or.error();
  const PreparedMap& prepared = *prepared_or;
  const bool physical = prepared.model == ModelKind::physical;
  const bool sun_spectrum = physical && params.sequence.sun_color != "off";
  if (sun_spectrum && !params.light.spectrum.empty() && params.light.spectrum != "d65" &&
      params.light.spectrum != "sun")
    log.warn("--light-spectrum " + params.light.spectrum +
             " is not used: a sequence is lit by the sun's spectrum (--sun-color off keeps a fixed one)");
  auto choice = select_backend(params.run.backend, threads, log);
  if (!choice) return choice.error();
  Backend& backend = *choice->backend;
  if (!choice->note.empty()) log.note(choice->note);
  VT_TRY(backend.load(prepared));
  const double setup_ms = ms_since(t_start);

  // Which frames are already done (--resume): same key in their metadata.
  const std::string base_key = sequence_base_key(params, map);
  std::vector<bool> skip(all.size(), false);
  int skipped = 0;
  if (params.sequence.resume)
    for (const PlannedFrame* f : mine)
      if (frame_is_complete(f->path, frame_key(base_key, *f))) skip[f->index] = true, ++skipped;

  const int to_render = static_cast<int>(mine.size()) - skipped;
  log.note("sequence: " + std::to_string(all.size()) + " frames" +
           (shard.n > 1 ? ", shard " + params.sequence.shard + " has " + std::to_string(mine.size()) : "") +
           (skipped ? ", " + std::to_string(skipped) + " already complete" : "") + ", rendering " +
           std::to_string(to_render) + " on " + backend.description());

  const int jobs = params.sequence.jobs > 0 ? static_cast<int>(params.sequence.jobs) : resolve_threads(threads);
  WriterPool pool(jobs, static_cast<std::size_t>(jobs), *wopt);

  // Frames are reported in order: a frame's line is printed once it and all before it are done.
  std::map<int, double> finished;  // index -> ms
  std::size_t next_report = 0;
  int written = 0;
  auto report = [&](bool final_flush) {
    for (auto& [index, ms] : pool.take_done()) {
      finished[index] = ms;
      ++written;
    }
    while (next_report < mine.size()) {
      const PlannedFrame& f = *mine[next_report];
      Json j = planned_frame_json(f);
      j.set("path", f.path);
      if (skip[f.index]) {
        j.set("skipped", true);
      } else {
        auto it = finished.find(f.index);
        if (it == finished.end()) break;
        j.set("skipped", false);
        j.set("ms", it->second);
      }
      if (emit) emit(j);
      ++next_report;
    }
    log.progress(written, to_render, final_flush);
  };

  double render_ms = 0;
  std::optional<Error> failure;
  for (const PlannedFrame* f : mine) {
    if (skip[f->index]) continue;
    Params p = params;
    p.light.pos.reset();
    p.light.dir = f->light_dir;
    // The direct sun's colour and strength, and nothing when it cannot reach the outer face
    // (below the horizon, or behind the window): such frames are rendered, honestly dark.
    const double k = f->lit ? 1.0 : 0.0;
    // The physical model takes the sun's colour and strength from its spectrum instead.
    const Vec3 sun = sun_spectrum ? Vec3{1, 1, 1} : f->light.color;
    p.light.color = {params.light.color.x * sun.x * k, params.light.color.y * sun.y * k,
                     params.light.color.z * sun.z * k};
    // The sky behind the window brightens from civil twilight to full day (whatever side
    // the sun is on: a north window is lit by the sky all day).
    const double day = daylight_fraction(f->sun.apparent_elevation_deg);
    p.light.sky = {params.light.sky.x * day, params.light.sky.y * day, params.light.sky.z * day};
    std::optional<spectral::LightSpectrum> spectrum;
    if (sun_spectrum) {
      spectral::LightSpectrum sun_light_spectrum;
      sun_light_spectrum.kind = spectral::LightSpectrum::sun;
      sun_light_spectrum.elevation_deg = f->sun.apparent_elevation_deg;
      sun_light_spectrum.turbidity = params.sequence.turbidity;
      spectrum = sun_light_spectrum;
    }
    auto model_frame = make_model_frame(p, geom, spectrum);
    if (!model_frame) return model_frame.error();
    const FrameConstants* frame = &model_frame->frame;
    WriteJob job;
    job.frame = f;
    job.started = Clock::now();
    const auto t0 = Clock::now();
    if (Status s = render_model(backend, *model_frame, job.image); !s.ok()) {
      failure = s.error();
      break;
    }
    if (wants_room(params)) {
      auto room = render_room(p, prepared, *model_frame, backend, threads);
      if (!room) {
        failure = room.error();
        break;
      }
      const std::pair<const std::string*, LinearRGB*> extra[] = {{&params.room.floor, &room->floor},
                                                                  {&params.room.scene, &room->scene}};
      for (const auto& [pattern, img] : extra) {
        if (pattern->empty()) continue;
        const std::string path = expand_frame_template(*pattern, f->index);
        auto format = room_output_format(params, path); // checked before the first frame
        if (!format) {
          failure = format.error();
          break;
        }
        job.extras.push_back({path, *format, std::move(*img)});
      }
      if (failure) break;
    }
    render_ms += ms_since(t0);
    Json info = frame_json(*frame);
    info.set("ref_thickness_mm", settings.ref_thickness_mm);
    {
      const Json model_info = model_json(*model_frame, params);
      for (const auto& [key, v] : model_info.members()) info.set(key, v);
      if (sun_spectrum) info.set("light_spectrum", "sun");
    }
    info.set("sun", planned_frame_json(*f));
    info.set("frame_key", frame_key(base_key, *f));
    job.metadata = output_metadata("sequence", backend.name(), params, cmd_sequence, info, input_name);
    job.metadata.emplace_back("vitrail:frame_key", frame_key(base_key, *f));
    job.metadata.emplace_back("vitrail:time", format_local_time(f->time));
    if (!pool.push(std::move(job))) break;
    report(false);
  }
  pool.finish();
  report(true);
  if (!failure) failure = pool.error();
  if (failure) return *failure;

  Json summary = Json::object();
  summary.set("type", "sequence");
  summary.set("input", input_name);
  summary.set("frames", static_cast<long long>(all.size()));
  summary.set("shard", shard.n > 1 ? Json(params.sequence.shard) : Json());
  summary.set("rendered", to_render);
  summary.set("skipped", skipped);
  summary.set("backend", backend.name());
  if (!choice->note.empty()) summary.set("backend_note", choice->note);
  Json timings = Json::object();
  timings.set("setup_ms", setup_ms);
  timings.set("render_ms", render_ms);
  timings.set("total_ms", ms_since(t_start));
  timings.set("per_frame_ms", to_render ? ms_since(t_start) / to_render : 0.0);
  summary.set("timings", timings);

  if (!params.sequence.contact_sheet.empty()) {
    VT_TRY(write_contact_sheet(all, params.sequence.contact_sheet, params, log));
    summary.set("contact_sheet", params.sequence.contact_sheet);
  }
  if (!params.sequence.video.empty()) {
    VT_TRY(write_video(all, params.sequence.video, params.sequence.fps, log));
    summary.set("video", params.sequence.video);
  }
  summary.set("params", params_json(params, cmd_sequence));
  return summary;
}

bool sequence_input_is_map(const std::string& input, const Params& params) {
  std::string ext;
  const auto dot = input.find_last_of('.');
  if (dot != std::string::npos && input.find('/', dot) == std::string::npos) ext = input.substr(dot);
  for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".exr" || params.map.lead_threshold.has_value();
}

namespace {
Result<Json> sequence_file_unguarded(const std::string& input, const std::string& out_pattern,
                                     const Params& params, const Log& log,
                                     const std::function<void(const Json&)>& emit);
} // namespace

Result<Json> sequence_file(const std::string& input, const std::string& out_pattern, const Params& params,
                           const Log& log, const std::function<void(const Json&)>& emit) {
  return without_exceptions(input, [&] { return sequence_file_unguarded(input, out_pattern, params, log, emit); });
}

namespace {
Result<Json> sequence_file_unguarded(const std::string& input, const std::string& out_pattern,
                                     const Params& params, const Log& log,
                                     const std::function<void(const Json&)>& emit) {
  VT_TRY(check_sequence(params, out_pattern)); // before reading anything
  if (sequence_input_is_map(input, params)) {
    auto map = read_map_source(input, map_read_options(params));
    if (!map) return map.error();
    for (const auto& w : map->warnings) log.warn(input + ": " + w);
    return run_sequence(*map, input, out_pattern, params, log, emit);
  }
  // A photo: segmented once, then the day is lit over that one map.
  if (!params.segment.save_map.empty()) VT_TRY(check_destination(params.segment.save_map));
  auto seg = segment_photo_file(input, params, log, false);
  if (!seg) return seg.error();
  if (!params.segment.save_map.empty()) {
    const MapSettings s = resolve_map_settings(params, seg->map);
    VT_TRY(write_map_source(seg->map, params.segment.save_map, s.ref_thickness_mm, s.window_width_m, {}));
  }
  return run_sequence(seg->map, input, out_pattern, params, log, emit);
}

} // namespace

} // namespace vitrail
