#include "cli.hpp"

#include "core/atomic_file.hpp"
#include "core/version.hpp"
#include "params/param_table.hpp"
#include "relight/relight.hpp"
#include "sequence/sequence.hpp"
#include "sun/sun_report.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <iostream>
#include <unistd.h>
#include <map>
#include <string>
#include <vector>

namespace vitrail::cli {
namespace {

constexpr int exit_ok = 0, exit_failure = 1, exit_usage = 2;

void print_error(const std::string& line) { std::fprintf(stderr, "vitrail: error: %s\n", line.c_str()); }

int exit_code_for(const Error& e) { return e.kind == ErrorKind::usage ? exit_usage : exit_failure; }

// CLI11 2.1 would read '-0.3,0.5,-0.8' as a short option.  Every table option that takes a
// value is rewritten '--name=value' when its value starts with '-', as is '-o -'.
std::vector<std::string> normalise_args(int argc, char** argv) {
  std::vector<std::string> args(argv, argv + argc);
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
    if (has_next && a.rfind("--", 0) == 0 && args[k + 1].size() > 1 && args[k + 1][0] == '-') {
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
                                                        : "NAME");
      }
      opt->group(def.group);
      // Scripts override a value by appending the option again: the last one wins.
      if (def.type != ParamType::flag) opt->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
      options[def.name] = opt;
    }
  }

  // Applies what the user gave, on top of the table's defaults.
  Result<Params> params() const {
    Params p = default_params();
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
    log.info = [](const std::string& m) { std::fprintf(stderr, "vitrail: %s\n", m.c_str()); };
    log.warning = [](const std::string& m) { std::fprintf(stderr, "vitrail: warning: %s\n", m.c_str()); };
    // A progress bar only for a person watching: never in logs or pipes.
    if (::isatty(STDERR_FILENO))
      log.on_progress = [](int done, int total, bool final) {
        const int width = 30, filled = total > 0 ? done * width / total : width;
        std::fprintf(stderr, "\rvitrail: [%s%s] %d/%d frames", std::string(filled, '#').c_str(),
                     std::string(width - filled, '.').c_str(), done, total);
        if (final) std::fputc('\n', stderr);
        std::fflush(stderr);
      };
  }
  return log;
}

void emit_json(const Params& p, const Json& j) {
  if (!p.run.json) return;
  std::fputs((j.dump() + "\n").c_str(), stdout);
  std::fflush(stdout);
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

} // namespace

int run(int argc, char** argv) {
  install_interrupt_cleanup();
  CLI::App app{"vitrail: turns photos into stained-glass windows and lights them as real glass "
               "is lit (Kim, Ming & Kim's illumination model)."};
  app.name("vitrail");
  app.set_version_flag("--version", std::string("vitrail ") + version);
  app.require_subcommand(1);
  app.footer("Exit status: 0 success, 2 bad usage or parameter, 1 any other failure.\n"
             "Run 'vitrail COMMAND --help' for the options of a command.");

  // ---- relight ---------------------------------------------------------------------------
  CLI::App* relight = app.add_subcommand(
      "relight", "light a map source (EXR from 'segment', or any painted image) and write the window");
  std::string relight_in, relight_out;
  relight->add_option("MAP", relight_in, "map source: multi-channel EXR, or a painted image with "
                                          "black lead lines")
      ->required();
  relight->add_option("-o,--output", relight_out, "output image (.png .jpg .tif .exr .webp .hdr), '-' for stdout")
      ->required()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  TableOptions relight_opts{cmd_relight, {}, {}, {}};
  relight_opts.add_to(*relight);

  // ---- sequence --------------------------------------------------------------------------
  CLI::App* sequence = app.add_subcommand(
      "sequence", "render a day of frames: the window lit by the moving sun, a frame every --every");
  std::string sequence_in, sequence_out;
  sequence->add_option("MAP", sequence_in, "map source (EXR from 'segment', or a painted image)")->required();
  sequence->add_option("-o,--output", sequence_out,
                       "frame path template with one frame number, e.g. 'frames/day_%04d.png'")
      ->required()
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  TableOptions sequence_opts{cmd_sequence, {}, {}, {}};
  sequence_opts.add_to(*sequence);

  // ---- sun -------------------------------------------------------------------------------
  CLI::App* sun = app.add_subcommand("sun", "print where the sun is (NOAA solar equations) and, with "
                                            "--facing, the light direction in a window's frame");
  TableOptions sun_opts{cmd_sun, {}, {}, {}};
  sun_opts.add_to(*sun);

  const std::vector<std::string> args = normalise_args(argc, argv);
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
    print_error(one_line(e.what()) + " (see 'vitrail --help')");
    return exit_usage;
  }

  if (relight->parsed()) {
    auto params = relight_opts.params();
    if (!params) {
      print_error(params.error().what());
      return exit_code_for(params.error());
    }
    const Log log = make_log(*params);
    auto result = relight_file(relight_in, relight_out, *params, log);
    if (!result) {
      print_error(result.error().what());
      return exit_code_for(result.error());
    }
    emit_json(*params, *result);
    log.note("wrote " + relight_out);
    return exit_ok;
  }
  if (sequence->parsed()) {
    auto params = sequence_opts.params();
    if (!params) {
      print_error(params.error().what());
      return exit_code_for(params.error());
    }
    const Log log = make_log(*params);
    const Params& p = *params;
    auto result = sequence_file(sequence_in, sequence_out, p, log, [&](const Json& frame) { emit_json(p, frame); });
    if (!result) {
      print_error(result.error().what());
      return exit_code_for(result.error());
    }
    emit_json(p, *result);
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
