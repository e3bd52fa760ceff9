#pragma once
// The programs' shared command-line rules: an option's value follows it as
// the next argument or after '=' (--lcm-url=URL); a bad command line is a
// UsageError naming the option and what it expects.

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace wbc::model {

// Bad command line: the message says which option and what is expected.
class UsageError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

struct CommandLineArgument {
  std::string name;   // "--lcm-url" (the whole argument when it has no '=')
  std::string value;  // what follows '=', if has_value
  bool has_value = false;
};

// "--name=value" split at its first '='; anything else as it is.
inline CommandLineArgument SplitArgument(const std::string& argument) {
  const auto eq = argument.find('=');
  if (argument.rfind("--", 0) != 0 || eq == std::string::npos) return {argument, "", false};
  return {argument.substr(0, eq), argument.substr(eq + 1), true};
}

// An id of the wbc messages (robot_state_t.session,
// controller_status_t.sender, joint_command_t.sender): a non-zero 64-bit
// integer, decimal, 0x hex or 0 octal (strtoll base 0), 0 being the
// messages' "none". False, *id untouched, for anything else.
inline bool ParseMessageId(const std::string& text, int64_t* id) {
  char* end = nullptr;
  errno = 0;
  const long long value = std::strtoll(text.c_str(), &end, 0);
  if (text.empty() || end != text.c_str() + text.size() || errno != 0 || value == 0) return false;
  *id = value;
  return true;
}

// Walks a program's arguments (argv[1..]) one option at a time:
//   for (ArgumentCursor a(args); a.Next();)
//     if (a.name() == "--duration") o.duration_s = a.Number(0.0, true); ...
class ArgumentCursor {
 public:
  explicit ArgumentCursor(const std::vector<std::string>& args) : args_(args) {}

  // Moves to the next argument; false when there is none.
  bool Next() {
    if (next_ >= args_.size()) return false;
    current_ = SplitArgument(args_[next_++]);
    return true;
  }
  const std::string& name() const { return current_.name; }

  // The option's value (after '=' or the next argument).
  std::string Value() {
    if (current_.has_value) return current_.value;
    if (next_ >= args_.size()) throw UsageError(current_.name + ": expects a value");
    return args_[next_++];
  }
  // For a flag: refuses "--flag=value".
  void NoValue() const {
    if (current_.has_value) throw UsageError(current_.name + ": takes no value");
  }
  // A finite number >= min (or > min when !min_inclusive).
  double Number(double min, bool min_inclusive) {
    const std::string text = Value();
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
      throw UsageError(current_.name + ": expected a number, got '" + text + "'");
    if (min_inclusive ? value < min : value <= min)
      throw UsageError(current_.name + ": expected a number " + (min_inclusive ? ">= " : "> ") +
                       std::to_string(min) + ", got " + text);
    return value;
  }
  // An id of the wbc messages (ParseMessageId).
  int64_t Id() {
    const std::string text = Value();
    int64_t id = 0;
    if (!ParseMessageId(text, &id))
      throw UsageError(current_.name + ": expected a non-zero integer (decimal or 0x hex), got '" +
                       text + "'");
    return id;
  }
  // Refuses the current argument as unknown.
  [[noreturn]] void Unknown() const {
    throw UsageError("unknown option '" + args_[next_ - 1] + "'");
  }

 private:
  const std::vector<std::string>& args_;
  std::size_t next_ = 0;
  CommandLineArgument current_;
};

}  // namespace wbc::model
