// Many inputs in one call: `vitrail render a.jpg b.jpg -o 'out/{stem}.png' --jobs 2`.  Each
// input's output comes from the -o template; one bad input is reported and the others still
// complete; --shard K/N takes every N-th input from K, so a folder can be spread over
// machines.  Standard input ('-') is buffered to a temporary file first.
#pragma once

#include "core/atomic_file.hpp"
#include "core/json.hpp"
#include "core/result.hpp"
#include "params/params.hpp"

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace vitrail {

struct BatchItem {
  int index = 0;      // position among all inputs (before sharding), what {index} becomes
  std::string input;  // a path, or "-" for standard input
  std::string output; // the expanded -o
};

// Expands the template: {stem} (file name without extension), {name} (file name), {index}.
// With several inputs the template must tell them apart.  Errors name -o or --shard.
// The other outputs of a command (--floor, --scene, --preview, --save-map, --pattern,
// --cut-list) take the same placeholders as -o; with several inputs each must hold one, or
// they would overwrite each other (a usage error naming the option).  side_outputs_for()
// expands them for one item.
Status check_side_outputs(const Params& params, std::size_t inputs);
Params side_outputs_for(const Params& params, const BatchItem& item);
// The side outputs `expanded` (side_outputs_for's) will write: (what the file holds, path).
std::vector<std::pair<std::string, std::string>> written_side_outputs(const Params& expanded);

// The items of this shard (--shard K/N), after checking every output of every input, -o's and
// the side outputs': no two name one file (errors name the option and both inputs).
Result<std::vector<BatchItem>> plan_batch(const std::vector<std::string>& inputs, const std::string& out_template,
                                          const std::string& shard, const Params& params);

std::string expand_output_template(const std::string& pattern, const std::string& input, int index);

// The folders of an item's templated outputs (design.md section 4: 'out/{stem}/lit.png'),
// made before its job runs and removed again, if still empty, when the job fails: a failure
// leaves nothing behind.  Outputs without a placeholder keep their folders as given (a
// missing one is an error naming it).
class TemplateFolders {
public:
  // `params` holds the templates, `item` the expanded -o; errors name the output.
  Status make(const Params& params, const std::string& out_template, const BatchItem& item);
  void remove_if_empty(); // the ones made, deepest first
  ~TemplateFolders() = default;

private:
  std::vector<std::string> made_;
};

using BatchJob = std::function<Result<Json>(const BatchItem& item, const Params& params)>;
using BatchDone = std::function<void(const BatchItem& item, const Result<Json>& result)>;

// Runs `job` on every item, `jobs` at once (0: one per hardware thread, at most the items),
// each with an equal share of --threads.  `done` is called once per item, serialised, as items
// finish.  Returns how many failed.
int run_batch(const std::vector<BatchItem>& items, const Params& params, int jobs, const BatchJob& job,
              const BatchDone& done);

// The extension a buffer of standard input is named with, from its first bytes (`head`, `n` of
// them): the sniffed format's (core/image_input.hpp), else ".stdin".  Never the buffer's
// random tail: OpenImageIO judges a name without an extension by its last letters, and a
// tail ending in "Qt" was read as a film (core/image_input.hpp says more).
const char* buffered_input_suffix(const unsigned char* head, std::size_t n);

// Standard input read to a temporary file named by buffered_input_suffix, removed on
// destruction.  Errors that name the temporary path are renamed to "standard input".
class StdinFile {
public:
  static Result<StdinFile> read_all(std::size_t max_bytes);
  StdinFile(StdinFile&&) noexcept;
  StdinFile& operator=(StdinFile&&) = delete;
  StdinFile(const StdinFile&) = delete;
  ~StdinFile();
  const std::string& path() const { return path_; }
  Error rename(Error e) const;

private:
  StdinFile() = default;
  std::string path_;
  std::unique_ptr<TempFileCleanup> cleanup_; // removed on SIGINT/SIGTERM/SIGHUP too
};

} // namespace vitrail
