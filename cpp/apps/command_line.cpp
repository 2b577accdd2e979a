#include "command_line.hpp"

namespace nico::apps {

namespace {

// `name` is what --help shows after the value's type; `requirement` is what an error says the value must be.
CLI::Validator number_check(bool (*accept)(double), const std::string& name, const std::string& requirement) {
  return CLI::Validator(
      [accept, requirement](std::string& text) {
        double value = 0.0;
        const bool ok = CLI::detail::lexical_cast(text, value) && accept(value);
        return ok ? std::string() : "'" + text + "' is not a number " + requirement;
      },
      name);
}

}  // namespace

void style_command_line(CLI::App& app) {
  app.option_defaults()->always_capture_default()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.get_formatter()->column_width(34);
  app.failure_message([](const CLI::App* failed, const CLI::Error& e) {
    return failed->get_name() + ": " + e.what() + "\nRun with --help for more information.\n";
  });
}

std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  return std::nullopt;
}

CLI::Validator positive() {
  return number_check([](double x) { return x > 0; }, "POSITIVE", "> 0");
}

CLI::Validator non_negative() {
  return number_check([](double x) { return x >= 0; }, "NONNEGATIVE", ">= 0");
}

CLI::Option* add_robot(CLI::App& app, std::string& path) {
  return app
      .add_option("--robot", path,
                  "the robot's description: the robot.toml beside its MJCF, naming its joints, cameras and scenes")
      ->type_name("PATH")
      ->capture_default_str();
}

CLI::Option* add_lcm_url(CLI::App& app, std::string& url) {
  return app.add_option("--lcm-url", url, "LCM URL (default: $LCM_DEFAULT_URL, else LCM's default)")->type_name("URL");
}

CLI::Option* add_duration(CLI::App& app, double& seconds) {
  return app.add_option("--duration", seconds, "stop after this many seconds of wall time (0: at SIGINT/SIGTERM)")
      ->type_name("S");
}

CLI::Option* add_max_age(CLI::App& app, double& seconds, const std::string& what) {
  return app.add_option("--max-age", seconds, "reject " + what + " older than this by their utime [s]")
      ->type_name("S")
      ->check(positive());
}

CLI::Option* add_json(CLI::App& app, bool& json, const std::string& contents) {
  return app.add_flag("--json", json, "at exit print one JSON object as the last stdout line (" + contents + ")");
}

}  // namespace nico::apps
