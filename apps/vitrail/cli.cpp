#include "cli.hpp"

#include "core/atomic_file.hpp"
#include "core/quiet_stderr.hpp"
#include "core/version.hpp"
#include "params/command_table.hpp"
#include "params/config_file.hpp"
#include "params/param_table.hpp"
#include "relight/relight.hpp"
#include "batch/batch.hpp"
#include "segment/segment.hpp"
#include "sequence/sequence.hpp"
#include "sun/sun_report.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <functional>
#include <iostream>
#include <unistd.h>
#include <map>
#include <string>
#include <vector>

namespace vitrail::cli {
namespace {

constexpr int exit_ok = 0, exit_failure = 1, exit_usage = 2;

void print_error(const std::string& line) { std::fprintf(user_stderr(), "vitrail: error: %s\n", line.c_str()); }

int exit_code_for(const Error& e) { return e.kind == ErrorKind::usage ? exit_usage : exit_failure; }

// '-0.3,0.5,-0.8', '-07:00', '-.5': a value, not an option.
bool is_negative_value(const std::string& arg) {
  return arg.size() > 1 && arg[0] == '-' && (std::isdigit(static_cast<unsigned char>(arg[1])) || arg[1] == '.');
}

// CLI11 2.1 would read '-0.3,0.5,-0.8' as a short option.  Every table option that takes a
// value is rewritten '--name=value' when its value starts with '-', as is '-o -'.
std::vector<std::string> normalise_args(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  out.reserve(args.size());
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& a = args[k];
    const bool has_next = k + 1 < args.size();
    if (has_next && (a == "-o" || a == "--output") && args[k + 1] == "-") {
      out.push_back("--output=-");
      ++k;
      continue;
    }
    // Only a value that reads as a number or a vector: in '--tiles -o out.png' the '-o' is
    // the next option, and --tiles has no value.
    if (has_next && is_negative_value(args[k + 1]) && a.rfind("--", 0) == 0) {
      const ParamDef* def = find_param(a.substr(2));
      if (def && def->type != ParamType::flag) {
        out.push_back(a + "=" + args[k + 1]);
        ++k;
        continue;
      }
    }
    out.push_back(a);
  }
  return out;
}

// An option that takes a value, followed by another option or by nothing: CLI11 would take
// the next option as the value ('--tiles -o out.png' gave "--output is required").  Returns
// the option, or "".
std::string option_missing_its_value(const std::vector<std::string>& args) {
  for (std::size_t k = 1; k < args.size(); ++k) {
    const std::string& a = args[k];
    if (a == "--") break;
    const bool is_output = a == "-o" || a == "--output";
    const ParamDef* def = a.rfind("--", 0) == 0 && a.find('=') == std::string::npos ? find_param(a.substr(2)) : nullptr;
    if (!is_output && (!def || def->type == ParamType::flag)) continue;
    if (k + 1 == args.size()) return a;
    const std::string& next = args[k + 1];
    if (next.size() > 1 && next[0] == '-' && !is_negative_value(next)) return a; // the next option
    ++k; // the value
  }
  return "";
}

const CommandDef& command_def(unsigned command) {
  for (const CommandDef& c : command_table())
    if (c.bit == command) return c;
  return command_table().front(); // every Command bit has an entry (command_table.cpp)
}

const char* command_name(unsigned command) { return command_def(command).name; }

// One subcommand's options, generated from the table.
struct TableOptions {
  unsigned command = 0;
  std::map<std::string, std::string> values; // option name -> raw text
  std::map<std::string, bool> flags;
  std::map<std::string, CLI::Option*> options;

  void add_to(CLI::App& app) {
    for (const ParamDef& def : param_table()) {
      if (!(def.commands & command)) continue;
      const std::string flag = std::string("--") + def.name;
      CLI::Option* opt = nullptr;
      if (def.type == ParamType::flag) {
        opt = app.add_flag(flag, flags[def.name], help_text(def));
      } else {
        opt = app.add_option(flag, values[def.name], help_text(def));
        opt->type_name(def.type == ParamType::vec3      ? "X,Y,Z"
                       : def.type == ParamType::integer ? "INT"
                       : def.type == ParamType::real    ? "NUM"
                       : def.type == ParamType::path    ? "FILE"
                                                        : "NAME");
      }
      opt->group(def.group);
      // Scripts override a value by appending the option again: the last one wins.
      if (def.type != ParamType::flag) opt->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
      options[def.name] = opt;
    }
  }

  // Applies what the user gave on top of the table's defaults: first --config's file, then
  // the command line, which wins.
  Result<Params> params() const {
    Params p = default_params();
    const CLI::Option* config = options.at("config");
    if (config->count() > 0) {
      const std::string path = values.at("config");
      auto file = read_config_file(path, command, command_name(command));
      if (!file) return file.error();
      for (const ConfigValue& v : *file) {
        VT_TRY(set_param(p, *v.def, v.text));
        if (options.at(v.def->name)->count() == 0 &&
            std::find(p.run.from_config.begin(), p.run.from_config.end(), v.def->name) == p.run.from_config.end())
          p.run.from_config.emplace_back(v.def->name);
      }
    }
    for (const ParamDef& def : param_table()) {
      if (!(def.commands & command)) continue;
      const CLI::Option* opt = options.at(def.name);
      if (opt->count() == 0) continue;
      const std::string text = def.type == ParamType::flag ? "true" : values.at(def.name);
      VT_TRY(set_param(p, def, text));
    }
    return p;
  }
};

Log make_log(const Params& p) {
  Log log;
  if (!p.run.quiet) {
    log.info = [](const std::string& m) { std::fprintf(user_stderr(), "vitrail: %s\n", m.c_str()); };
    log.warning = [](const std::string& m) { std::fprintf(user_stderr(), "vitrail: warning: %s\n", m.c_str()); };
    // A progress bar only for a person watching: never in logs or pipes.
    if (::isatty(STDERR_FILENO))
      log.on_progress = [](int done, int total, bool final) {
        const int width = 30, filled = total > 0 ? done * width / total : width;
        std::fprintf(user_stderr(), "\rvitrail: [%s%s] %d/%d frames", std::string(filled, '#').c_str(),
                     std::string(width - filled, '.').c_str(), done, total);
        if (final) std::fputc('\n', user_stderr());
        std::fflush(user_stderr());
      };
  }
  return log;
}

void emit_json(const Params& p, const Json& j) {
  if (!p.run.json) return;
  std::fputs((j.dump() + "\n").c_str(), stdout);
  std::fflush(stdout);
}

// A sequence has one input: its objects carry input_index 0, as a batch's do theirs.
Json with_input_index(Json j) {
  j.set("input_index", 0);
  return j;
}

// `vitrail sun` for a person: one line per quantity, from the same JSON as --json.
void print_sun_report(const Json& j) {
  auto num = [&](const char* key) {
    const Json* v = j.find(key);
    return v ? v->dump() : std::string("-");
  };
  std::printf("time                    %s\n", j.find("time")->dump().c_str());
  std::printf("azimuth                 %s deg (from north, clockwise)\n", num("azimuth_deg").c_str());
  std::printf("elevation               %s deg (geometric)\n", num("elevation_deg").c_str());
  std::printf("zenith                  %s deg (geometric)\n", num("zenith_deg").c_str());
  std::printf("apparent elevation      %s deg (with refraction)\n", num("apparent_elevation_deg").c_str());
  if (j.find("sun_cct_k")) std::printf("direct sun              %s K\n", num("sun_cct_k").c_str());
  if (j.find("light_dir")) {
    std::printf("light_dir               %s (window facing %s deg)\n", num("light_dir").c_str(), num("facing_deg").c_str());
    std::printf("lit from outside        %s\n", num("lit").c_str());
  }
}

// The commands that turn inputs into outputs, one output per input.
struct FileCommand {
  CLI::App* app = nullptr;
  TableOptions options;
  std::vector<std::string> inputs;
  std::string output;
  Result<Json> (*run)(const std::string& in, const std::string& out, const Params&, const Log&) = nullptr;
};

// The positional input's help, and for a batch command how several inputs name their outputs.
std::string input_help(const CommandDef& d) {
  return std::string(d.input_help) +
         (d.many_inputs ? " (several inputs: -o holds {stem}, {name} or {index}; '-' reads standard input)" : "");
}

void add_file_command(CLI::App& parent, FileCommand& c, unsigned command,
                      Result<Json> (*run)(const std::string&, const std::string&, const Params&, const Log&)) {
  const CommandDef& d = command_def(command);
  c.app = parent.add_subcommand(d.name, d.summary);
  c.app->add_option(d.input_name, c.inputs, input_help(d))->required();
  c.app->add_option("-o,--output", c.output, d.output_help)
      ->required()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  c.options.command = command;
  c.options.add_to(*c.app);
  c.run = run;
}

// Runs `job` with `params`; a usage error that names an option only a --config file gave is
// no error of the command line's (issue 22, item 3): one shared file serves several commands
// and outputs, and its time of day for sequences is no fault of a PNG's render.  The option
// is put back to its default and the job run again (usage errors come before any work).
Result<Json> ignoring_inapplicable_config(Params params, const std::function<Result<Json>(const Params&)>& job) {
  for (;;) {
    Result<Json> r = job(params);
    if (r || r.error().kind != ErrorKind::usage) return r;
    const std::string& subject = r.error().subject;
    if (subject.rfind("--", 0) != 0) return r;
    const std::string name = subject.substr(2);
    auto& configured = params.run.from_config;
    const auto it = std::find(configured.begin(), configured.end(), name);
    const ParamDef* def = find_param(name);
    if (it == configured.end() || !def) return r;
    configured.erase(it);
    reset_param(params, *def);
  }
}

// How a batch's lines name an input.
std::string input_name(const std::string& input) { return input == "-" ? "standard input" : input; }

// The log of one input of a batch: every line names the input (issue 22, item 5), so that
// messages from inputs run side by side (--jobs) can be told apart.
Log log_for_input(const Log& log, const std::string& input) {
  Log l = log;
  const std::string name = input_name(input);
  if (log.info) l.info = [info = log.info, name](const std::string& m) { info(name + ": " + m); };
  if (log.warning) l.warning = [warning = log.warning, name](const std::string& m) { warning(name + ": " + m); };
  return l;
}

// An error line in a batch names its input, unless it does already.
std::string error_for_input(const Error& e, const std::string& input, bool single) {
  const std::string what = e.what();
  const std::string name = input_name(input);
  if (single || what.find(name) != std::string::npos) return what;
  return name + ": " + what;
}

int run_file_command(const FileCommand& c) {
  auto params = c.options.params();
  if (!params) {
    print_error(params.error().what());
    return exit_code_for(params.error());
  }
  // Every output of every input is checked before any work (lib/batch/batch.hpp).
  auto items = plan_batch(c.inputs, c.output, params->sequence.shard, *params);
  if (!items) {
    print_error(items.error().what());
    return exit_code_for(items.error());
  }
  const Log log = make_log(*params);
  const bool single = c.inputs.size() == 1;
  if (items->empty())
    log.note("--shard " + params->sequence.shard + ": none of the " + std::to_string(c.inputs.size()) +
             " input(s) falls to this shard; nothing to do");
  int last_code = exit_ok;
  const int failed = run_batch(
      *items, *params, static_cast<int>(params->sequence.jobs),
      [&](const BatchItem& item, const Params& shared) -> Result<Json> {
        const Params p = side_outputs_for(shared, item);
        const Log item_log = single ? log : log_for_input(log, item.input);
        // A template's folders ('out/{stem}/lit.png') are made for the item, and go again if
        // it fails.
        TemplateFolders folders;
        VT_TRY(folders.make(shared, c.output, item));
        auto run_item = [&]() -> Result<Json> {
          if (item.input != "-")
            return ignoring_inapplicable_config(p, [&](const Params& q) { return c.run(item.input, item.output, q, item_log); });
          auto in = StdinFile::read_all(std::size_t(4) << 30);
          if (!in) return in.error();
          auto r = ignoring_inapplicable_config(p, [&](const Params& q) { return c.run(in->path(), item.output, q, item_log); });
          if (!r) return in->rename(r.error());
          r->set("input", "-");
          return r;
        };
        Result<Json> r = run_item();
        if (!r) folders.remove_if_empty();
        return r;
      },
      [&](const BatchItem& item, const Result<Json>& r) {
        const Log item_log = single ? log : log_for_input(log, item.input);
        if (!r) {
          print_error(error_for_input(r.error(), item.input, single));
          last_code = exit_code_for(r.error());
          if (params->run.json && item.output != "-") { // stdout is the image's when -o -
            Json j = Json::object();
            j.set("input", item.input);
            j.set("input_index", item.index);
            j.set("output", item.output);
            j.set("error", r.error().what());
            emit_json(*params, j);
          }
          return;
        }
        if (params->run.json) {
          // Results arrive in completion order (--jobs): the index tells them apart.
          Json j = *r;
          j.set("input_index", item.index);
          emit_json(*params, j);
        }
        if (item.output != "-") item_log.note("wrote " + item.output);
        for (const auto& [what, path] : written_side_outputs(side_outputs_for(*params, item)))
          item_log.note("wrote " + what + " " + path);
      });
  if (failed == 0) return exit_ok;
  if (!single) log.note(std::to_string(failed) + " of " + std::to_string(items->size()) + " inputs failed");
  return single ? last_code : exit_failure;
}

// The command that the first argument names, if it names one, and where its help is.
const CommandDef* command_named(const std::vector<std::string>& args) {
  if (args.size() > 1)
    for (const CommandDef& c : command_table())
      if (args[1] == c.name) return &c;
  return nullptr;
}
std::string help_for(const CommandDef* command) {
  return command ? std::string("vitrail ") + command->name + " --help" : "vitrail --help";
}

// Levenshtein distance, for "did you mean" (names are short).
std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

// The closest of `names` to `word`, if it is close enough to be what was meant.
std::string closest(const std::string& word, const std::vector<std::string>& names) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& n : names) {
    const std::size_t d = edit_distance(word, n);
    if (d < best_d) best_d = d, best = n;
  }
  const std::size_t allowed = std::max<std::size_t>(1, word.size() / 3);
  return best_d <= allowed ? best : "";
}

// The options a command takes, as typed ('--tiles'), for suggestions.
std::vector<std::string> option_names(unsigned command) {
  std::vector<std::string> out = {"--output", "--help"};
  for (const ParamDef& def : param_table())
    if (def.commands & command) out.push_back(std::string("--") + def.name);
  return out;
}

// CLI11's parse errors, said the way vitrail says the rest: the command's own help, a close
// match for a mistyped option or command, and no CLI11 jargon.
std::string parse_error_line(const CLI::ParseError& e, const std::vector<std::string>& args) {
  std::string what = one_line(e.what());
  const CommandDef* command = command_named(args);
  const std::string help = help_for(command);
  if (!command && args.size() > 1 && !args[1].empty() && args[1][0] != '-') {
    std::vector<std::string> names;
    for (const CommandDef& c : command_table()) names.emplace_back(c.name);
    const std::string near = closest(args[1], names);
    return "'" + args[1] + "' is not a command" + (near.empty() ? "" : " (did you mean " + near + "?)") +
           "; the commands are segment, relight, render, sequence and sun (see 'vitrail --help')";
  }
  const std::string extra_one = "The following argument was not expected: ";
  const std::string extra_many = "The following arguments were not expected: ";
  for (const std::string& prefix : {extra_one, extra_many})
    if (what.rfind(prefix, 0) == 0) {
      const std::string first = what.substr(prefix.size(), what.find(' ', prefix.size()) - prefix.size());
      const std::string name = first.substr(0, first.find('='));
      if (name.rfind("-", 0) == 0) {
        const std::string near = command ? closest(name, option_names(command->bit)) : "";
        return name + ": unknown option" + (command ? std::string(" for ") + command->name : std::string()) +
               (near.empty() ? "" : " (did you mean " + near + "?)") + " (see '" + help + "')";
      }
      return "'" + first + "': unexpected argument (see '" + help + "')";
    }
  // "--tiles: 1 required INT missing": an option given without its value.
  const auto missing = what.find(" required ");
  if (missing != std::string::npos && what.size() > 8 && what.compare(what.size() - 8, 8, " missing") == 0 &&
      what.find(':') != std::string::npos && what.find(':') < missing) {
    const std::string option = what.substr(0, what.find(':'));
    const std::string type = what.substr(missing + 10, what.size() - 8 - missing - 10);
    return option + ": needs a value (" + type + ") (see '" + help + "')";
  }
  return what + " (see '" + help + "')";
}

} // namespace

int run(int argc, char** argv) {
  install_interrupt_cleanup();
  (void)user_stderr(); // opened before any decoding silences the libraries' stderr
  CLI::App app{std::string("vitrail: ") + program_summary() + "."};
  app.name("vitrail");
  app.set_version_flag("--version", std::string("vitrail ") + version);
  app.require_subcommand(1);
  app.footer(program_footer());

  FileCommand segment, relight, render;
  add_file_command(app, segment, cmd_segment, &segment_file);
  add_file_command(app, relight, cmd_relight, &relight_file);
  add_file_command(app, render, cmd_render, &render_file);

  // ---- sequence --------------------------------------------------------------------------
  const CommandDef& sequence_def = command_def(cmd_sequence);
  CLI::App* sequence = app.add_subcommand(sequence_def.name, sequence_def.summary);
  std::string sequence_in, sequence_out;
  sequence->add_option(sequence_def.input_name, sequence_in, input_help(sequence_def))->required();
  sequence->add_option("-o,--output", sequence_out, sequence_def.output_help)
      ->required()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  TableOptions sequence_opts{cmd_sequence, {}, {}, {}};
  sequence_opts.add_to(*sequence);

  // ---- sun -------------------------------------------------------------------------------
  const CommandDef& sun_def = command_def(cmd_sun);
  CLI::App* sun = app.add_subcommand(sun_def.name, sun_def.summary);
  TableOptions sun_opts{cmd_sun, {}, {}, {}};
  sun_opts.add_to(*sun);

  const std::vector<std::string> given(argv, argv + argc);
  if (const std::string opt = option_missing_its_value(given); !opt.empty()) {
    print_error(opt + ": needs a value (see '" + help_for(command_named(given)) + "')");
    return exit_usage;
  }
  const std::vector<std::string> args = normalise_args(given);
  std::vector<std::string> reversed(args.rbegin(), args.rend() - 1); // CLI11 parses a reversed vector
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    std::cout << app.help();
    return exit_ok;
  } catch (const CLI::CallForAllHelp&) {
    std::cout << app.help("", CLI::AppFormatMode::All);
    return exit_ok;
  } catch (const CLI::CallForVersion&) {
    std::cout << "vitrail " << version << "\n";
    return exit_ok;
  } catch (const CLI::ParseError& e) {
    // Subcommand help is thrown from the subcommand: print that one.
    if (e.get_exit_code() == static_cast<int>(CLI::ExitCodes::Success)) {
      for (CLI::App* sub : app.get_subcommands())
        if (sub->parsed()) {
          std::cout << sub->help();
          return exit_ok;
        }
      std::cout << app.help();
      return exit_ok;
    }
    print_error(parse_error_line(e, args));
    return exit_usage;
  }

  for (const FileCommand* c : {&segment, &relight, &render})
    if (c->app->parsed()) return run_file_command(*c);

  if (sequence->parsed()) {
    auto params = sequence_opts.params();
    if (!params) {
      print_error(params.error().what());
      return exit_code_for(params.error());
    }
    const Log log = make_log(*params);
    const Params& p = *params;
    Result<Json> result = Error::usage("INPUT", "standard input is not supported for sequences");
    if (sequence_in == "-") {
      auto in = StdinFile::read_all(std::size_t(4) << 30);
      if (!in) {
        result = in.error();
      } else {
        result = ignoring_inapplicable_config(p, [&](const Params& q) {
          return sequence_file(in->path(), sequence_out, q, log, [&](const Json& frame) { emit_json(q, with_input_index(frame)); });
        });
        if (!result) result = in->rename(result.error());
      }
    } else {
      result = ignoring_inapplicable_config(p, [&](const Params& q) {
        return sequence_file(sequence_in, sequence_out, q, log, [&](const Json& frame) { emit_json(q, with_input_index(frame)); });
      });
    }
    if (!result) {
      print_error(result.error().what());
      return exit_code_for(result.error());
    }
    emit_json(p, with_input_index(*result));
    return exit_ok;
  }
  if (sun->parsed()) {
    auto params = sun_opts.params();
    if (!params) {
      print_error(params.error().what());
      return exit_code_for(params.error());
    }
    auto report = sun_report(*params);
    if (!report) {
      print_error(report.error().what());
      return exit_code_for(report.error());
    }
    if (params->run.json) {
      emit_json(*params, *report);
    } else {
      print_sun_report(*report);
    }
    return exit_ok;
  }
  return exit_usage;
}

} // namespace vitrail::cli
