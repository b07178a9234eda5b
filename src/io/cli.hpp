// Minimal command-line parsing shared by the stage executables: named options
// ("--out PATH"), flags ("--force"), positional arguments, and --help text.
// Unknown options and missing values stop with a message and exit code 2.
#pragma once
#include <cerrno>
#include <cstdlib>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace io {

class CommandLine {
 public:
  // usage: the whole --help text (what the program does, every option).
  CommandLine(int argc, char** argv, std::string usage, std::set<std::string> valued_options,
              std::set<std::string> flags = {})
      : usage_(std::move(usage)) {
    for (int k = 1; k < argc; ++k) {
      std::string a = argv[k];
      if (a == "--help" || a == "-h") {
        std::cout << usage_ << "\n";
        std::exit(0);
      }
      if (a.rfind("--", 0) == 0) {
        if (flags.count(a)) {
          flags_.insert(a);
        } else if (valued_options.count(a)) {
          if (k + 1 >= argc) fail("option " + a + " needs a value");
          values_[a].push_back(argv[++k]);
        } else {
          fail("unknown option " + a);
        }
      } else {
        positional_.push_back(a);
      }
    }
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
  long long wholeInteger(const std::string& option, const std::string& text) const {
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(text.c_str(), &end, 10);
    if (text.empty() || errno != 0 || *end != '\0') fail(option + " = '" + text + "' is not a whole integer");
    return v;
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
  std::vector<std::string> positional_;
};

}  // namespace io
