#include "hardening/hardening_support.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <dirent.h>
#include <fcntl.h>
#include <fstream>
#include <sstream>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

namespace vitrail::hardening {

namespace OIIO = OIIO_NAMESPACE;

std::string fingerprint(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "missing";
  std::string bytes;
  if (S_ISDIR(st.st_mode)) {
    for (const auto& n : list_folder(path)) bytes += n + "\n";
    bytes = "folder:" + bytes;
  } else {
    bytes = test::read_file(path);
  }
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  return std::to_string(bytes.size()) + ":" + std::to_string(h);
}

bool image_is_readable(const std::string& path, std::string* why) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) {
    if (why) *why = OIIO::geterror();
    return false;
  }
  const OIIO::ImageSpec spec = in->spec();
  if (spec.width <= 0 || spec.height <= 0) {
    if (why) *why = "empty image";
    return false;
  }
  std::vector<float> px(static_cast<std::size_t>(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeFloat, px.data()) || in->has_error()) {
    if (why) *why = in->geterror();
    return false;
  }
  return true;
}

Corpus::Corpus() {
  const auto t0 = std::chrono::steady_clock::now();
  const std::string cmd = std::string("VITRAIL_MAKE_WINDOW='") + VITRAIL_MAKE_WINDOW_EXE + "' '" +
                          VITRAIL_SOURCE_DIR + "/scripts/make_corpus.sh' '" + dir_.path() + "/corpus'";
  if (std::system(cmd.c_str()) != 0) return; // names_ stays empty: the tests fail on it
  seconds_to_make = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::istringstream manifest(test::read_file(dir_.file("corpus/MANIFEST")));
  for (std::string l; std::getline(manifest, l);)
    if (!l.empty()) names_.push_back(l);
}

const Corpus& Corpus::get() {
  static const Corpus corpus;
  return corpus;
}

namespace {
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return "[" + s + "]";
}
} // namespace

std::string check_run(const BoundedRun& r, const Expect& e, const std::string& names, const std::string& out_folder,
                      const std::vector<std::string>& outputs) {
  std::ostringstream why;
  if (r.timed_out) why << "did not finish within its time bound (" << r.seconds << " s); ";
  if (r.signal != 0) why << "was killed by signal " << r.signal << "; ";
  const auto lines = r.err_lines();
  const auto entries = list_folder(out_folder);
  if (e.code == 0) {
    if (r.exit_code != 0) why << "exit " << r.exit_code << " instead of success; ";
    std::vector<std::string> want;
    for (const auto& o : outputs) want.push_back(o.substr(o.find_last_of('/') + 1));
    std::sort(want.begin(), want.end());
    if (entries != want) why << "output folder holds " << join(entries) << ", expected " << join(want) << "; ";
    for (const auto& o : outputs) {
      std::string w;
      if (test::file_exists(o) && !image_is_readable(o, &w)) why << o << " is not readable (" << w << "); ";
    }
    for (const auto& l : lines)
      if (l.rfind("vitrail: error: ", 0) == 0) why << "an error line on success: " << l << "; ";
  } else {
    if (r.exit_code != e.code) why << "exit " << r.exit_code << " instead of " << e.code << "; ";
    int errors = 0;
    for (const auto& l : lines) {
      if (l.rfind("vitrail: error: ", 0) == 0) {
        ++errors;
        if (l.find(names) == std::string::npos) why << "the error line does not name '" << names << "': " << l << "; ";
        if (l.find(e.text) == std::string::npos) why << "the error line does not say '" << e.text << "': " << l << "; ";
      } else if (l.rfind("vitrail: ", 0) != 0) {
        why << "a line that is not vitrail's: '" << l << "'; ";
      }
    }
    if (errors != 1) why << errors << " error lines instead of one; ";
    if (!entries.empty()) why << "something was written: " << join(entries) << "; ";
  }
  const std::string s = why.str();
  if (s.empty()) return s;
  return s + "stderr: " + r.err.substr(0, 2000);
}

const char* command_name(Command c) {
  switch (c) {
  case Command::segment: return "segment";
  case Command::relight: return "relight";
  case Command::render: return "render";
  case Command::sequence: return "sequence";
  case Command::sun: return "sun";
  }
  return "";
}

bool is_exr(const std::string& name) { return name.size() > 4 && name.substr(name.size() - 4) == ".exr"; }

// The command line for one run of `c` on `input`, writing into `out` (a fresh folder), and the
// outputs that a success must leave there.
std::vector<std::string> command_line(Command c, const std::string& input, const std::string& out,
                                      std::vector<std::string>& outputs) {
  switch (c) {
  case Command::segment:
    outputs = {out + "/map.exr"};
    return {"segment", input, "-o", out + "/map.exr"};
  case Command::relight:
    outputs = {out + "/lit.png"};
    return {"relight", input, "-o", out + "/lit.png", "--backend", "cpu"};
  case Command::render:
    outputs = {out + "/lit.png"};
    return {"render", input, "-o", out + "/lit.png", "--backend", "cpu"};
  case Command::sequence: // two frames, 12:00 and 12:10
    outputs = {out + "/day_0000.png", out + "/day_0001.png"};
    return {"sequence", input, "-o", out + "/day_%04d.png", "--lat", "48.85", "--lon", "2.35", "--date",
            "2024-06-21", "--utc-offset", "+02:00", "--from", "12:00", "--to", "12:10", "--every", "10m",
            "--facing", "180", "--backend", "cpu"};
  case Command::sun:
    outputs = {};
    return {"sun", "--lat", "48.85", "--lon", "2.35", "--time", "2024-06-21T12:00:00+02:00", "--facing", "180"};
  }
  return {};
}

} // namespace vitrail::hardening
