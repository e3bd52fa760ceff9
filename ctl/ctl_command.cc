#include "ctl/ctl_command.h"

#include <cmath>
#include <cstdlib>

#include "model/command_line.h"

namespace wbc::ctl {
namespace {

using model::UsageError;

constexpr CommandKind kCommands[] = {
    CommandKind::kMove,  CommandKind::kPose,  CommandKind::kPosture,
    CommandKind::kActivate, CommandKind::kLimit, CommandKind::kGains,
    CommandKind::kEstop, CommandKind::kReset, CommandKind::kStatus};

std::string CommandList() {
  std::string list;
  for (const CommandKind k : kCommands) list += (list.empty() ? "" : ", ") + std::string(CommandName(k));
  return list;
}

// An option is "--name"; "-0.1" is a number (move's dz), "-h" the short help.
bool IsOption(const std::string& arg) { return arg.rfind("--", 0) == 0 || arg == "-h"; }

bool IsGlobalOption(const std::string& name) {
  return name == "--lcm-url" || name == "--channel-prefix" || name == "--timeout" ||
         name == "--stack" || name == "--urdf" || name == "--srdf" || name == "--mjcf" || name == "--key";
}

double Number(const std::string& what, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !std::isfinite(value))
    throw UsageError(what + ": expected a finite number, got '" + text + "'");
  return value;
}

constexpr std::size_t kAny = static_cast<std::size_t>(-1);  // no upper bound

void RequireCount(const std::string& command, const std::vector<std::string>& positionals,
                  std::size_t min, std::size_t max, const char* usage) {
  if (positionals.size() < min || positionals.size() > max)
    throw UsageError(command + ": expected " + usage + ", got " +
                     std::to_string(positionals.size()) + " argument" +
                     (positionals.size() == 1 ? "" : "s"));
}

NamedValue ParseNamedValue(const std::string& command, const std::string& text,
                           const char* unit) {
  const auto eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw UsageError(command + ": expected NAME=" + unit + ", got '" + text + "'");
  return {text.substr(0, eq), Number(command + ": " + text.substr(0, eq), text.substr(eq + 1))};
}

// The command's arguments after its name (args[first..]): positionals in
// order, and its own options, which may come anywhere among them.
Command ParseCommand(CommandKind kind, const std::vector<std::string>& args, std::size_t first,
                     bool* help) {
  Command c;
  c.kind = kind;
  const std::string name = CommandName(kind);
  const std::vector<std::string> rest(args.begin() + static_cast<std::ptrdiff_t>(first), args.end());
  std::vector<std::string> p;  // the positionals
  *help = false;
  for (model::ArgumentCursor a(rest); a.Next();) {
    const std::string& option = a.name();
    if (!IsOption(option)) {
      p.push_back(option);
    } else if (option == "--help" || option == "-h") {
      a.NoValue();
      *help = true;
    } else if (IsGlobalOption(option)) {
      throw UsageError(option + " is a global option: give it before the command");
    } else if (kind == CommandKind::kMove && option == "--duration") {
      c.duration_s = Number("--duration", a.Value());
      if (!(c.duration_s > 0)) throw UsageError("--duration: expected a number > 0 (s)");
    } else if (kind == CommandKind::kMove && option == "--profile") {
      const std::string profile = a.Value();
      if (profile == "linear") {
        c.profile = wbc::task_reference_t::PROFILE_LINEAR;
      } else if (profile == "minimum-jerk") {
        c.profile = wbc::task_reference_t::PROFILE_MINIMUM_JERK;
      } else {
        throw UsageError("--profile: expected linear or minimum-jerk, got '" + profile + "'");
      }
    } else if (kind == CommandKind::kStatus && option == "--once") {
      a.NoValue();
      c.once = true;
    } else {
      throw UsageError(name + ": unknown option '" + option + "'");
    }
  }
  if (*help) return c;
  switch (kind) {
    case CommandKind::kMove:
      RequireCount(name, p, 4, 4, "TASK dx dy dz");
      c.target = p[0];
      for (int i = 0; i < 3; ++i) c.xyz[i] = Number(name + ": d" + "xyz"[i], p[1 + i]);
      break;
    case CommandKind::kPose: {
      if (p.size() != 4 && p.size() != 8) RequireCount(name, p, 4, 4, "TASK x y z [qw qx qy qz]");
      c.target = p[0];
      for (int i = 0; i < 3; ++i) c.xyz[i] = Number(name + ": " + "xyz"[i], p[1 + i]);
      if (p.size() == 8) {
        double norm2 = 0.0;
        for (int i = 0; i < 4; ++i) {
          c.wxyz[i] = Number(name + ": q" + "wxyz"[i], p[4 + i]);
          norm2 += c.wxyz[i] * c.wxyz[i];
        }
        const double norm = std::sqrt(norm2);
        if (std::abs(norm - 1.0) > 1e-2)
          throw UsageError(name + ": expected a unit quaternion qw qx qy qz, its norm is " +
                           std::to_string(norm));
        for (double& q : c.wxyz) q /= norm;
        c.has_orientation = true;
      }
      break;
    }
    case CommandKind::kPosture:
      RequireCount(name, p, 2, kAny, "TASK JOINT=RAD...");
      c.target = p[0];
      for (std::size_t i = 1; i < p.size(); ++i) c.values.push_back(ParseNamedValue(name, p[i], "RAD"));
      break;
    case CommandKind::kActivate:
      RequireCount(name, p, 2, 2, "NAME on|off");
      c.target = p[0];
      if (p[1] == "on") {
        c.active = true;
      } else if (p[1] == "off") {
        c.active = false;
      } else {
        throw UsageError(name + ": expected on or off, got '" + p[1] + "'");
      }
      break;
    case CommandKind::kLimit: {
      // The constraint is the first argument unless it is already a JOINT=NM.
      const bool named = !p.empty() && p[0].find('=') == std::string::npos;
      RequireCount(name, p, named ? 2 : 1, kAny, "[CONSTRAINT] JOINT|GROUP=NM...");
      if (named) c.target = p[0];
      for (std::size_t i = named ? 1 : 0; i < p.size(); ++i) {
        c.values.push_back(ParseNamedValue(name, p[i], "NM"));
        if (!(c.values.back().value > 0))
          throw UsageError(name + ": " + c.values.back().name + ": expected a torque limit > 0 N m, got " +
                           p[i].substr(p[i].find('=') + 1));
      }
      break;
    }
    case CommandKind::kGains:
      RequireCount(name, p, 3, 3, "TASK LAMBDA WEIGHT");
      c.target = p[0];
      c.lambda = Number(name + ": LAMBDA", p[1]);
      c.weight = Number(name + ": WEIGHT", p[2]);
      if (!(c.lambda > 0 && c.lambda <= 1))
        throw UsageError(name + ": LAMBDA: expected a number in (0, 1], got " + p[1]);
      if (!(c.weight > 0)) throw UsageError(name + ": WEIGHT: expected a number > 0, got " + p[2]);
      break;
    case CommandKind::kEstop:
      RequireCount(name, p, 0, 1, "[REASON]");
      if (!p.empty()) c.reason = p[0];
      break;
    case CommandKind::kReset:
    case CommandKind::kStatus:
      RequireCount(name, p, 0, 0, "no arguments");
      break;
  }
  return c;
}

}  // namespace

const char* CommandName(CommandKind kind) {
  switch (kind) {
    case CommandKind::kMove: return "move";
    case CommandKind::kPose: return "pose";
    case CommandKind::kPosture: return "posture";
    case CommandKind::kActivate: return "activate";
    case CommandKind::kLimit: return "limit";
    case CommandKind::kGains: return "gains";
    case CommandKind::kEstop: return "estop";
    case CommandKind::kReset: return "reset";
    case CommandKind::kStatus: return "status";
  }
  return "?";
}

bool SendsReference(CommandKind kind) {
  switch (kind) {
    case CommandKind::kMove:
    case CommandKind::kPose:
    case CommandKind::kPosture:
    case CommandKind::kActivate:
    case CommandKind::kLimit:
    case CommandKind::kGains:
      return true;
    case CommandKind::kEstop:
    case CommandKind::kReset:
    case CommandKind::kStatus:
      return false;
  }
  return false;
}

CommandLine ParseCommandLine(const std::vector<std::string>& args) {
  CommandLine line;
  GlobalOptions& o = line.options;
  std::size_t i = 0;
  for (; i < args.size() && IsOption(args[i]); ++i) {
    const model::CommandLineArgument a = model::SplitArgument(args[i]);
    auto value = [&]() -> std::string {
      if (a.has_value) return a.value;
      if (i + 1 >= args.size()) throw UsageError(a.name + ": expects a value");
      return args[++i];
    };
    if (a.name == "--help" || a.name == "-h") {
      if (a.has_value) throw UsageError(a.name + ": takes no value");
      o.help = true;
      return line;
    } else if (a.name == "--lcm-url") {
      o.lcm_url = value();
    } else if (a.name == "--channel-prefix") {
      o.prefix = value();
    } else if (a.name == "--timeout") {
      o.timeout_s = Number("--timeout", value());
      if (!(o.timeout_s > 0)) throw UsageError("--timeout: expected a number > 0 (s)");
    } else if (a.name == "--stack") {
      o.stack = value();
    } else if (a.name == "--urdf") {
      o.urdf = value();
    } else if (a.name == "--srdf") {
      o.srdf = value();
    } else if (a.name == "--mjcf") {
      o.mjcf = value();
    } else if (a.name == "--key") {
      o.key = value();
    } else if (a.name == "--config") {
      throw UsageError("--config is now --stack");
    } else {
      throw UsageError("unknown option '" + args[i] + "'");
    }
  }
  if (i >= args.size()) throw UsageError("a command is required: " + CommandList());
  const std::string name = args[i];
  for (const CommandKind kind : kCommands) {
    if (name != CommandName(kind)) continue;
    bool help = false;
    line.command = ParseCommand(kind, args, i + 1, &help);
    o.help = help;
    return line;
  }
  throw UsageError("unknown command '" + name + "'; commands are " + CommandList());
}

}  // namespace wbc::ctl
