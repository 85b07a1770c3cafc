#include "CommandLine.h"

#include "kinonav/common/YamlFields.h"

#include "kinonav/common/FileSystem.h"
#include "kinonav/common/InputError.h"
#include <filesystem>
#include <iostream>
#include <sstream>

namespace kinonav::cli {

CommandLine::CommandLine(std::string command, std::string usage, std::string description,
                         std::vector<OptionSpec> options, std::string positionalName)
    : command_(std::move(command)),
      usage_(std::move(usage)),
      description_(std::move(description)),
      positionalName_(std::move(positionalName)),
      program_("kinonav " + command_),
      options_(std::move(options)) {
  options_.push_back({"help", "", "show this help"});
}

const OptionSpec* CommandLine::find(const std::string& name) const {
  for (const auto& o : options_)
    if (o.name == name) return &o;
  return nullptr;
}

void CommandLine::fail(const std::string& message) const {
  throw UsageError(program_ + ": " + message + "\nusage: " + usage_ + "\n(see '" + program_ + " --help')");
}

bool CommandLine::parse(const std::vector<std::string>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) == 0 && a.size() > 2) {
      std::string name = a.substr(2), value;
      bool inlineValue = false;
      const auto eq = name.find('=');
      if (eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        inlineValue = true;
      }
      const OptionSpec* spec = find(name);
      if (!spec) fail("unknown option '--" + name + "'");
      if (name == "help") {
        std::cout << helpText();
        return false;
      }
      if (spec->valueName.empty()) {
        if (inlineValue) fail("option '--" + name + "' takes no value");
        value = "1";
      } else if (!inlineValue) {
        if (i + 1 >= args.size()) fail("option '--" + name + "' needs a value " + spec->valueName);
        value = args[++i];
      }
      auto& slot = values_[name];
      if (!slot.empty() && !spec->repeatable) fail("option '--" + name + "' given more than once");
      slot.push_back(value);
    } else if (a == "-h") {
      std::cout << helpText();
      return false;
    } else {
      if (positionalName_.empty()) fail("unexpected argument '" + a + "'");
      if (!positional_.empty()) fail("only one " + positionalName_ + " may be given, got '" + a + "' too");
      positional_.push_back(a);
    }
  }
  return true;
}

bool CommandLine::has(const std::string& name) const { return values_.count(name) > 0; }

std::string CommandLine::value(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) fail("missing required option '--" + name + "'");
  return it->second.back();
}

std::string CommandLine::valueOr(const std::string& name, const std::string& fallback) const {
  return has(name) ? value(name) : fallback;
}

std::vector<std::string> CommandLine::values(const std::string& name) const {
  const auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

double CommandLine::number(const std::string& name, double fallback) const {
  if (!has(name)) return fallback;
  double v = 0.0;
  if (!parseFiniteDouble(value(name), v)) fail("option '--" + name + "': expected a finite number, got '" + value(name) + "'");
  return v;
}

double CommandLine::positiveNumber(const std::string& name, double fallback) const {
  const double v = number(name, fallback);
  if (!(v > 0.0)) fail("option '--" + name + "': must be > 0, got '" + valueOr(name, std::to_string(fallback)) + "'");
  return v;
}

int CommandLine::integer(const std::string& name, int fallback) const {
  if (!has(name)) return fallback;
  double v = 0.0;
  if (!parseFiniteDouble(value(name), v) || v != static_cast<double>(static_cast<long long>(v)) || v > 2e9 || v < -2e9)
    fail("option '--" + name + "': expected an integer, got '" + value(name) + "'");
  return static_cast<int>(v);
}

std::vector<double> CommandLine::numberList(const std::string& option, const std::string& text, std::size_t minCount,
                                            std::size_t maxCount, const std::string& shape) const {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    double v = 0.0;
    if (!parseFiniteDouble(item, v)) fail("option '--" + option + "': expected " + shape + ", got '" + text + "'");
    out.push_back(v);
  }
  if (!text.empty() && text.back() == ',') fail("option '--" + option + "': expected " + shape + ", got '" + text + "'");
  if (out.size() < minCount || out.size() > maxCount)
    fail("option '--" + option + "': expected " + shape + ", got '" + text + "'");
  return out;
}

std::string CommandLine::helpText() const {
  std::ostringstream os;
  os << "usage: " << usage_ << "\n\n" << description_ << "\n\noptions:\n";
  for (const auto& o : options_) {
    std::string left = "  --" + o.name + (o.valueName.empty() ? "" : " " + o.valueName);
    if (left.size() < 30) left.resize(30, ' ');
    else left += "  ";
    os << left << o.help << (o.repeatable ? " (repeatable)" : "") << "\n";
  }
  return os.str();
}

CommandTable& CommandTable::instance() {
  static CommandTable table;
  return table;
}

std::string dataPath(const std::string& relative) {
  namespace fs = std::filesystem;
  if (const char* root = std::getenv("KINONAV_DATA_DIR")) {
    const fs::path p = fs::path(root) / relative;
    if (pathExists(p)) return p.string();
  }
  for (const char* root : {KINONAV_SOURCE_DIR, KINONAV_INSTALL_DATA_DIR}) {
    const fs::path p = fs::path(root) / relative;
    if (pathExists(p)) return p.string();
  }
  return (fs::path(KINONAV_SOURCE_DIR) / relative).string();
}

int runWithExitCodes(const std::string& program, const std::function<int()>& body) {
  try {
    return body();
  } catch (const UsageError& e) {
    std::cerr << e.what() << "\n";
    return kExitBadInput;
  } catch (const kinonav::InputError& e) {
    std::cerr << program << ": " << e.what() << "\n";
    return kExitBadInput;
  } catch (const kinonav::NoSolutionError& e) {
    std::cerr << program << ": no solution: " << e.what() << "\n";
    return kExitNoSolution;
  } catch (const std::exception& e) {
    std::cerr << program << ": internal error: " << e.what() << "\n";
    return kExitInternal;
  }
}

}  // namespace kinonav::cli
