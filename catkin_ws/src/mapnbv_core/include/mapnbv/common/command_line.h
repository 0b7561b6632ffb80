#pragma once
// Command-line conventions shared by every tool: `-h`/`--help` prints the usage to stdout and
// exits 0; an unknown option, a missing or malformed value, or a missing required argument
// prints what was wrong and the usage to stderr and exits 2.
//
//   cli::Parser p(argc, argv, kUsage);
//   while (p.next()) {
//     if (p.flag() == "--out") out = p.value();
//     else if (p.flag() == "--runs") runs = p.intIn(1, 1000);
//     else if (p.positional()) inputs.push_back(p.flag());   // only where the tool takes them
//     else p.unknown();
//   }
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace mapnbv {
namespace cli {

class Parser {
 public:
  Parser(int argc, char** argv, const char* usage) : argc_(argc), argv_(argv), usage_(usage) {
    const std::string a0 = argc > 0 ? argv[0] : "tool";
    const auto slash = a0.find_last_of('/');
    program_ = slash == std::string::npos ? a0 : a0.substr(slash + 1);
  }

  // Advances to the next argument; false at the end. Handles -h/--help itself.
  bool next() {
    if (++i_ >= argc_) return false;
    flag_ = argv_[i_];
    if (flag_ == "-h" || flag_ == "--help") {
      std::fputs(usage_, stdout);
      std::exit(0);
    }
    return true;
  }
  const std::string& flag() const { return flag_; }
  // An argument that is not an option (does not start with '-', or is "-" alone).
  bool positional() const { return flag_.empty() || flag_[0] != '-' || flag_ == "-"; }

  std::string value() {
    if (i_ + 1 >= argc_) fail(flag_ + ": missing value");
    return argv_[++i_];
  }
  double number() {
    const std::string f = flag_, v = value();
    char* end = nullptr;
    const double d = std::strtod(v.c_str(), &end);
    if (v.empty() || *end || !std::isfinite(d)) fail(f + ": expected a number, got '" + v + "'");
    return d;
  }
  long long integer() {
    const std::string f = flag_, v = value();
    char* end = nullptr;
    const long long x = std::strtoll(v.c_str(), &end, 10);
    if (v.empty() || *end) fail(f + ": expected an integer, got '" + v + "'");
    return x;
  }
  int intIn(long long lo, long long hi) {
    const std::string f = flag_;
    const long long x = integer();
    if (x < lo || x > hi)
      fail(f + ": expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(x));
    return static_cast<int>(x);
  }
  double doubleIn(double lo, double hi) {
    const std::string f = flag_;
    const double x = number();
    if (!(x >= lo && x <= hi))
      fail(f + ": expected a value in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + std::to_string(x));
    return x;
  }

  [[noreturn]] void unknown() const {
    fail(positional() ? "unexpected argument '" + flag_ + "'" : "unknown option '" + flag_ + "'");
  }
  [[noreturn]] void fail(const std::string& message) const {
    std::fprintf(stderr, "%s: %s\n%s", program_.c_str(), message.c_str(), usage_);
    std::exit(2);
  }

 private:
  int argc_;
  char** argv_;
  const char* usage_;
  std::string program_, flag_;
  int i_ = 0;
};

// "a,b,c" -> {a, b, c}: a list option's items (empty items dropped).
inline std::vector<std::string> splitList(const std::string& list) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= list.size()) {
    std::size_t end = list.find(',', start);
    if (end == std::string::npos) end = list.size();
    if (end > start) out.push_back(list.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

}  // namespace cli
}  // namespace mapnbv
