// Command-line parsing shared by the stage executables, over CLI11: named options
// ("--out PATH"), flags ("--force"), positional arguments, and --help text.
// Unknown options and missing values stop with a message and exit code 2.
#pragma once
#include <CLI/CLI.hpp>
#include <cerrno>
#include <cstdlib>
#include <exception>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "io/number_text.hpp"

namespace io {

class CommandLine {
 public:
  // usage: the whole --help text (what the program does, every option). The tokens are
  // read by CLI11 (each valued option takes one value per occurrence, "--opt=value" too);
  // values are checked where they are read (getInteger), naming the option.
  CommandLine(int argc, char** argv, std::string usage, std::set<std::string> valued_options,
              std::set<std::string> flags = {})
      : usage_(std::move(usage)) {
    for (int k = 1; k < argc; ++k) {
      const std::string a = argv[k];
      if (a == "--help" || a == "-h") {
        std::cout << usage_ << "\n";
        std::exit(0);
      }
      const std::string name = a.substr(0, a.find('='));
      if (a.rfind("--", 0) == 0 && !valued_options.count(name) && !flags.count(name)) fail("unknown option " + a);
    }
    CLI::App app;
    app.set_help_flag();  // the usage text above instead of CLI11's
    for (const std::string& name : valued_options)
      app.add_option(name, values_[name])
          ->expected(1)
          ->allow_extra_args(false)
          ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
    for (const std::string& name : flags) app.add_flag(name, flag_counts_[name]);
    app.add_option("inputs", positional_);
    try {
      app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
      fail(e.what());
    }
    for (auto it = values_.begin(); it != values_.end();) it = it->second.empty() ? values_.erase(it) : std::next(it);
    for (const auto& [name, count] : flag_counts_)
      if (count > 0) flags_.insert(name);
  }
  bool has(const std::string& option) const { return values_.count(option) || flags_.count(option); }
  std::string get(const std::string& option) const {
    auto it = values_.find(option);
    if (it == values_.end()) fail("missing required option " + option);
    return it->second.back();
  }
  std::string get(const std::string& option, const std::string& fallback) const {
    auto it = values_.find(option);
    return it == values_.end() ? fallback : it->second.back();
  }
  std::vector<std::string> getAll(const std::string& option) const {
    auto it = values_.find(option);
    return it == values_.end() ? std::vector<std::string>{} : it->second;
  }
  // The option's value as a whole integer or number ("2x", "1.5" for an integer and
  // "abc" are refused with the option's name).
  long long getInteger(const std::string& option) const { return wholeInteger(option, get(option)); }
  long long getInteger(const std::string& option, long long fallback) const {
    return has(option) ? getInteger(option) : fallback;
  }
  // ... and in [lo, hi], refused with its name, value and range.
  long long getInteger(const std::string& option, long long lo, long long hi) const {
    return inRange(option, getInteger(option), lo, hi);
  }
  long long getInteger(const std::string& option, long long fallback, long long lo, long long hi) const {
    return inRange(option, getInteger(option, fallback), lo, hi);
  }
  long long inRange(const std::string& option, long long v, long long lo, long long hi) const {
    if (v < lo || v > hi)
      fail(option + " = " + std::to_string(v) + " is out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }
  long long wholeInteger(const std::string& option, const std::string& text) const {
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || errno != 0 || *end != '\0') fail(option + " = '" + text + "' is not a whole integer");
    return v;
  }
  // The option's value as a finite number (io::parseNumber) in [lo, hi], refused with its
  // name, value and range.
  double getNumber(const std::string& option, double lo, double hi) const {
    const std::string text = get(option);
    double v = 0.0;
    try {
      v = parseNumber(text, option);
    } catch (const std::exception& e) {
      fail(e.what());
    }
    if (!(v >= lo && v <= hi)) {
      std::ostringstream range;
      range << "[" << lo << ", " << hi << "]";
      fail(option + " = " + text + " is out of range " + range.str());
    }
    return v;
  }
  double getNumber(const std::string& option, double fallback, double lo, double hi) const {
    return has(option) ? getNumber(option, lo, hi) : fallback;
  }
  const std::vector<std::string>& positional() const { return positional_; }
  [[noreturn]] void fail(const std::string& message) const {
    std::cerr << "error: " << message << "\n(run with --help for the options)\n";
    std::exit(2);
  }

 private:
  std::string usage_;
  std::map<std::string, std::vector<std::string>> values_;
  std::set<std::string> flags_;
  std::map<std::string, int> flag_counts_;
  std::vector<std::string> positional_;
};

// A stage's main: runs `body`, reporting an exception as "error: what" (exit 1).
inline int runReportingErrors(int argc, char** argv, const std::function<int(int, char**)>& body) {
  try {
    return body(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

// `PROGRAM COMMAND [options]`: runs commands[COMMAND] with argv from COMMAND on; no
// command or --help prints the usage, an unknown one is refused (exit 2), and an
// exception is reported as "error: PROGRAM COMMAND: what" (exit 1).
inline int runSubCommand(const std::string& program, const std::string& usage,
                         const std::map<std::string, std::function<int(int, char**)>>& commands, int argc,
                         char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::cout << usage;
    return argc < 2 ? 2 : 0;
  }
  const auto it = commands.find(argv[1]);
  if (it == commands.end()) {
    std::cerr << "error: unknown command \"" << argv[1] << "\"\n" << usage;
    return 2;
  }
  try {
    return it->second(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "error: " << program << " " << argv[1] << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace io
