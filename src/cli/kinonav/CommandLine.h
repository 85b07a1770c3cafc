#pragma once
// Strict option parsing for kinonav subcommands: every option is declared with its help text;
// unknown options, missing values and malformed numbers are UsageErrors (exit code 2).

#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace kinonav::cli {

class UsageError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

struct OptionSpec {
  std::string name;      // without the leading "--"
  std::string valueName; // empty for a flag without value
  std::string help;
  bool repeatable = false;
};

class CommandLine {
public:
  CommandLine(std::string command, std::string usage, std::string description, std::vector<OptionSpec> options,
              std::string positionalName = "");
  /// Parses argv (after the subcommand). Returns false when --help was given (help already printed).
  bool parse(const std::vector<std::string>& args);

  bool has(const std::string& name) const;
  std::string value(const std::string& name) const;  ///< last value; UsageError if absent
  std::string valueOr(const std::string& name, const std::string& fallback) const;
  std::vector<std::string> values(const std::string& name) const;
  const std::vector<std::string>& positional() const { return positional_; }

  double number(const std::string& name, double fallback) const;           ///< finite number
  double positiveNumber(const std::string& name, double fallback) const;   ///< > 0
  int integer(const std::string& name, int fallback) const;
  /// "X,Y[,...]" with between minCount and maxCount finite numbers.
  std::vector<double> numberList(const std::string& option, const std::string& text, std::size_t minCount,
                                 std::size_t maxCount, const std::string& shape) const;

  std::string helpText() const;
  [[noreturn]] void fail(const std::string& message) const;
  /// Name used in messages, "kinonav <command>" unless set (kinonav-simrobot sets its own).
  void setProgramName(std::string name) { program_ = std::move(name); }

private:
  const OptionSpec* find(const std::string& name) const;
  std::string command_, usage_, description_, positionalName_, program_;
  std::vector<OptionSpec> options_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

/// A subcommand registers itself from its own source file with a static Registrar.
struct Command {
  std::string name;
  std::string summary;
  std::function<int(const std::vector<std::string>&)> run;
};

class CommandTable {
public:
  static CommandTable& instance();
  void add(Command c) { commands_[c.name] = std::move(c); }
  const std::map<std::string, Command>& commands() const { return commands_; }

private:
  std::map<std::string, Command> commands_;
};

struct CommandRegistrar {
  CommandRegistrar(std::string name, std::string summary, std::function<int(const std::vector<std::string>&)> run) {
    CommandTable::instance().add({std::move(name), std::move(summary), std::move(run)});
  }
};

/// Exit codes of the design: 0 ok, 1 internal error, 2 bad input or usage, 3 no solution.
enum ExitCode : int { kExitOk = 0, kExitInternal = 1, kExitBadInput = 2, kExitNoSolution = 3 };

/// Runs \p body and turns what it throws into the design's exit codes, with the message on stderr:
/// UsageError as is (2); InputError (2), NoSolutionError (3) and any other exception (1, "internal
/// error") after "\p program: ". The one error boundary of the kinonav programs' main().
int runWithExitCodes(const std::string& program, const std::function<int()>& body);

/// Default paths of bundled data, resolved relative to the source tree or the install prefix.
std::string dataPath(const std::string& relative);

}  // namespace kinonav::cli
