#include "batch/batch.hpp"

#include "core/atomic_file.hpp"
#include "core/image_input.hpp"
#include "core/parallel.hpp"
#include "sequence/frame_plan.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <map>
#include <mutex>
#include <thread>
#include <unistd.h>

namespace vitrail {
namespace {

std::string base_name(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::string stem_of(const std::string& path) {
  const std::string name = base_name(path);
  const auto dot = name.find_last_of('.');
  return dot == std::string::npos || dot == 0 ? name : name.substr(0, dot);
}

bool has_placeholder(const std::string& t) {
  return t.find("{stem}") != std::string::npos || t.find("{name}") != std::string::npos ||
         t.find("{index}") != std::string::npos;
}

void replace_all(std::string& s, const std::string& from, const std::string& to) {
  for (std::size_t pos = s.find(from); pos != std::string::npos; pos = s.find(from, pos + to.size()))
    s.replace(pos, from.size(), to);
}

} // namespace

std::string expand_output_template(const std::string& pattern, const std::string& input, int index) {
  std::string out = pattern;
  const std::string shown = input == "-" ? "stdin" : input;
  replace_all(out, "{stem}", stem_of(shown));
  replace_all(out, "{name}", base_name(shown));
  replace_all(out, "{index}", std::to_string(index));
  return out;
}

namespace {

// Every output of a command but -o: each takes -o's placeholders, and with several inputs must
// hold one (issue 22, item 1).
struct SideOutput {
  const char* option;
  std::string& (*at)(Params&);
  const char* what; // for "wrote ...": what the file holds
};
const SideOutput side_outputs[] = {
    // In the order segment and render check their outputs' clashes (check_distinct_outputs).
    {"--save-map", +[](Params& p) -> std::string& { return p.segment.save_map; }, "the map"},
    {"--preview", +[](Params& p) -> std::string& { return p.segment.preview; }, "the flat window"},
    {"--pattern", +[](Params& p) -> std::string& { return p.segment.pattern; }, "the cartoon"},
    {"--cut-list", +[](Params& p) -> std::string& { return p.segment.cut_list; }, "the cut list"},
    {"--floor", +[](Params& p) -> std::string& { return p.room.floor; }, "the floor's light pool"},
    {"--scene", +[](Params& p) -> std::string& { return p.room.scene; }, "the scene"},
};

} // namespace

Status check_side_outputs(const Params& params, std::size_t inputs) {
  Params p = params;
  for (const SideOutput& o : side_outputs) {
    const std::string& t = o.at(p);
    if (inputs > 1 && !t.empty() && !has_placeholder(t))
      return Error::usage(o.option, "with several inputs, it must hold {stem}, {name} or {index} like -o, or every "
                                    "input would write it (got '" + t + "')");
  }
  return {};
}

std::vector<std::pair<std::string, std::string>> written_side_outputs(const Params& expanded) {
  Params p = expanded;
  std::vector<std::pair<std::string, std::string>> out;
  for (const SideOutput& o : side_outputs)
    if (!o.at(p).empty()) out.emplace_back(o.what, o.at(p));
  return out;
}

Status TemplateFolders::make(const Params& params, const std::string& out_template, const BatchItem& item) {
  std::vector<std::string> paths;
  if (has_placeholder(out_template) && item.output != "-") paths.push_back(item.output);
  Params templates = params, expanded = side_outputs_for(params, item);
  for (const SideOutput& o : side_outputs)
    if (has_placeholder(o.at(templates))) paths.push_back(o.at(expanded));
  auto parent = [](const std::string& p) {
    const auto slash = p.find_last_of('/');
    return slash == std::string::npos ? std::string() : p.substr(0, slash);
  };
  for (const std::string& path : paths) {
    VT_TRY(check_destination(path, true)); // the nearest existing folder must be writable
    // The missing folders, deepest first, so that a failure can take them away again.
    std::vector<std::string> missing;
    for (std::string f = parent(path); !f.empty() && !std::filesystem::exists(f); f = parent(f)) missing.push_back(f);
    VT_TRY(make_output_folders(path));
    made_.insert(made_.end(), missing.begin(), missing.end());
  }
  return {};
}

void TemplateFolders::remove_if_empty() {
  // Deepest first (a longer path is never the parent of a shorter one).
  std::sort(made_.begin(), made_.end(), [](const std::string& a, const std::string& b) { return a.size() > b.size(); });
  for (const std::string& f : made_) ::rmdir(f.c_str()); // fails, harmlessly, unless empty
  made_.clear();
}

Params side_outputs_for(const Params& params, const BatchItem& item) {
  Params p = params;
  for (const SideOutput& o : side_outputs) {
    std::string& t = o.at(p);
    if (!t.empty()) t = expand_output_template(t, item.input, item.index);
  }
  return p;
}

Result<std::vector<BatchItem>> plan_batch(const std::vector<std::string>& inputs, const std::string& out_template,
                                          const std::string& shard_text, const Params& params) {
  if (inputs.empty()) return Error::usage("INPUT", "no input given");
  if (inputs.size() > 1 && !has_placeholder(out_template))
    return Error::usage("-o", "with several inputs, -o must hold {stem}, {name} or {index} to tell their outputs "
                              "apart (got '" + out_template + "')");
  if (std::count(inputs.begin(), inputs.end(), std::string("-")) > 1)
    return Error::usage("INPUT", "standard input ('-') can be read only once");
  if (inputs.size() > 1 && out_template == "-")
    return Error::usage("-o", "several inputs cannot all be written to standard output");
  VT_TRY(check_side_outputs(params, inputs.size()));
  auto shard = parse_shard(shard_text);
  if (!shard) return shard.error();
  // Every output of every input, before any work (and of every shard's, so that machines
  // sharing a folder cannot write over each other): two that name one file are refused.
  // Files are compared as check_distinct_outputs compares them (output_file_key).
  std::vector<BatchItem> items;
  std::map<std::string, std::pair<std::string, std::string>> owner; // file -> (input, option)
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    BatchItem it{static_cast<int>(k), inputs[k], expand_output_template(out_template, inputs[k], static_cast<int>(k))};
    std::vector<std::pair<std::string, std::string>> outputs; // (option, path)
    if (it.output != "-") outputs.emplace_back("-o", it.output);
    Params expanded = side_outputs_for(params, it);
    for (const SideOutput& o : side_outputs)
      if (!o.at(expanded).empty() && o.at(expanded) != "-") outputs.emplace_back(o.option, o.at(expanded));
    for (const auto& [option, path] : outputs) {
      const std::string key = output_file_key(path);
      if (key == "/dev/null") continue; // a sink takes any number of outputs
      const auto [pos, fresh] = owner.emplace(key, std::make_pair(it.input, option));
      if (fresh) continue;
      const auto& [other_input, other_option] = pos->second;
      if (other_input == it.input && inputs.size() == 1)
        return Error::usage(option, "names the same file as " + other_option + " ('" + path + "'): one would replace "
                                    "the other");
      return Error::usage(option, "inputs '" + other_input + "' (" + other_option + ") and '" + it.input + "' (" +
                                      option + ") would both write '" + path + "' (use {stem}, {name} or {index})");
    }
    if (static_cast<int>(k) % shard->n == shard->k) items.push_back(std::move(it));
  }
  return items;
}

int run_batch(const std::vector<BatchItem>& items, const Params& params, int jobs, const BatchJob& job,
              const BatchDone& done) {
  if (items.empty()) return 0;
  const int hw = resolve_threads(0);
  const int workers = std::clamp(jobs > 0 ? jobs : std::min(hw, 2), 1, static_cast<int>(items.size()));
  // Each job gets its share of the threads, so that jobs x threads stays at the cores.
  Params per_item = params;
  const int threads = resolve_threads(static_cast<int>(params.run.threads));
  per_item.run.threads = std::max(1, threads / workers);

  std::atomic<std::size_t> next{0};
  std::atomic<int> failed{0};
  std::mutex report;
  auto work = [&] {
    for (std::size_t k = next.fetch_add(1); k < items.size(); k = next.fetch_add(1)) {
      Result<Json> r = job(items[k], per_item);
      if (!r.ok()) ++failed;
      std::lock_guard<std::mutex> lock(report);
      done(items[k], r);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < workers; ++t) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return failed.load();
}

const char* buffered_input_suffix(const unsigned char* head, std::size_t n) {
  const SniffedFormat* format = sniff_image_format(head, n);
  return format ? format->suffix : ".stdin";
}

Result<StdinFile> StdinFile::read_all(std::size_t max_bytes) {
  std::vector<char> buf(1 << 16);
  // Fills `buf` (short reads and EINTR retried) until it is full or standard input ends: how
  // many bytes it holds, or -1 with errno set.
  auto fill = [&]() -> ssize_t {
    std::size_t have = 0;
    while (have < buf.size()) {
      const ssize_t n = ::read(STDIN_FILENO, buf.data() + have, buf.size() - have);
      if (n == 0) break;
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) return -1;
      have += static_cast<std::size_t>(n);
    }
    return static_cast<ssize_t>(have);
  };
  auto read_failed = [] { return Error::input("standard input", std::string("read failed: ") + std::strerror(errno)); };
  auto too_large = [&] {
    return Error::input("standard input", "is larger than " + std::to_string(max_bytes >> 20) + " MiB");
  };
  // The first block is read before the temporary file is made, so that its name can end in
  // the extension of what it holds (see buffered_input_suffix).
  ssize_t n = fill();
  if (n < 0) return read_failed();
  if (n == 0) return Error::input("standard input", "is empty (0 bytes)");

  StdinFile f;
  const char* suffix = buffered_input_suffix(reinterpret_cast<const unsigned char*>(buf.data()), static_cast<std::size_t>(n));
  const int fd = make_temp_file("stdin", suffix, f.path_);
  if (fd < 0) return Error::runtime("standard input", std::string("cannot buffer it: ") + std::strerror(errno));
  f.cleanup_ = std::make_unique<TempFileCleanup>(f.path_);
  std::size_t total = 0;
  for (;;) {
    total += static_cast<std::size_t>(n);
    if (total > max_bytes) {
      ::close(fd);
      return too_large();
    }
    if (const int e = write_all(fd, buf.data(), static_cast<std::size_t>(n))) {
      ::close(fd);
      return Error::runtime("standard input", std::string("cannot buffer it in the temporary folder ($TMPDIR): ") +
                                                  std::strerror(e));
    }
    if (static_cast<std::size_t>(n) < buf.size()) break; // standard input ended
    n = fill();
    if (n < 0) {
      const Error e = read_failed();
      ::close(fd);
      return e;
    }
    if (n == 0) break;
  }
  ::close(fd);
  return f;
}

StdinFile::StdinFile(StdinFile&& o) noexcept : path_(std::move(o.path_)), cleanup_(std::move(o.cleanup_)) {
  o.path_.clear();
}

StdinFile::~StdinFile() {
  if (!path_.empty()) ::unlink(path_.c_str());
  cleanup_.reset();
}

Error StdinFile::rename(Error e) const {
  if (e.subject == path_) e.subject = "standard input";
  const auto pos = e.message.find(path_);
  if (pos != std::string::npos) e.message.replace(pos, path_.size(), "standard input");
  return e;
}

} // namespace vitrail
