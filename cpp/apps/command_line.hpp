#pragma once
/// The standalone binaries' command lines: CLI11 in one style, and the options several of them share.

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

namespace nico::apps {

/// Gives `app` the binaries' style: --help shows each default, a repeated option's last value wins, and an error
/// reads "<name>: <message>" on stderr.
void style_command_line(CLI::App& app);

/// Parses the command line; returns the exit code when the binary should stop at once: 0 after --help (printed on
/// stdout), 2 after a bad command line (explained on stderr).
std::optional<int> parse_command_line(CLI::App& app, int argc, char** argv);

/// Numbers > 0 and >= 0. Unlike CLI::PositiveNumber and CLI::NonNegativeNumber these reject NaN.
CLI::Validator positive();
CLI::Validator non_negative();

/// --robot PATH: the robot's description (robot.toml); `path` holds the default, Nico's.
CLI::Option* add_robot(CLI::App& app, std::string& path);
/// --lcm-url URL (default: $LCM_DEFAULT_URL, else LCM's default).
CLI::Option* add_lcm_url(CLI::App& app, std::string& url);
/// --duration S: stop after S seconds of wall time (default 0: until SIGINT/SIGTERM).
CLI::Option* add_duration(CLI::App& app, double& seconds);
/// --max-age S: reject `what` (commands, messages) older than S seconds by their utime; S > 0.
CLI::Option* add_max_age(CLI::App& app, double& seconds, const std::string& what);
/// --json: at exit one JSON object as the last stdout line; `contents` says what it holds.
CLI::Option* add_json(CLI::App& app, bool& json, const std::string& contents);

}  // namespace nico::apps
