#include "kinonav/benchmarking/PlannerArenaDatabase.h"

#include "kinonav/benchmarking/ExternalCommand.h"

#include <unistd.h>

#include <filesystem>
#include <stdexcept>

namespace kinonav {

namespace fs = std::filesystem;

namespace {

/// Box plots of the solved runs per planner and bars of success; every figure written to a
/// temporary file and renamed.
constexpr const char* kPlotScript = R"PY(
import os, sqlite3, sys
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

db, prefix = sys.argv[1], sys.argv[2]
con = sqlite3.connect(db)
columns = {row[1] for row in con.execute("PRAGMA table_info(runs)")}
wanted = ["time", "solved", "valid", "kinodynamic_cost", "effort", "duration"]
missing = [c for c in wanted if c not in columns]
if missing:
    sys.exit("database %s has no run column(s) %s" % (db, ", ".join(missing)))
rows = con.execute("SELECT p.id, p.name, r.time, r.solved, r.valid, r.kinodynamic_cost, r.effort, r.duration "
                   "FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id ORDER BY p.id").fetchall()

def label(name):
    for p in ("geometric_", "control_"):
        if name.startswith(p):
            return name[len(p):]
    return name

order, data = [], {}
for _, name, time, solved, valid, cost, effort, duration in rows:
    n = label(name)
    if n not in data:
        order.append(n)
        data[n] = {"time": [], "solved": [], "valid": [], "kinodynamic_cost": [], "effort": [], "duration": []}
    d = data[n]
    d["time"].append(time)
    d["solved"].append(1 if solved else 0)
    d["valid"].append(1 if valid else 0)
    if solved:
        for key, v in (("kinodynamic_cost", cost), ("effort", effort), ("duration", duration)):
            if v is not None:
                d[key].append(v)

def save(fig, name):
    path = "%s_%s.png" % (prefix, name)
    tmp = path + ".tmp.png"
    fig.savefig(tmp, dpi=110, bbox_inches="tight")
    plt.close(fig)
    os.replace(tmp, path)
    print(path)

width = max(5.0, 0.9 * len(order) + 2.0)
for key, title, ylabel, log in (("time", "Planning time", "time [s]", True),
                                ("kinodynamic_cost", "Kinodynamic cost J + rho T + rho_c J_c (solved runs)", "cost", False),
                                ("effort", "Effort J (solved runs)", "J [m^2/s^3]", False),
                                ("duration", "Executed duration T (solved runs)", "T [s]", False)):
    fig, ax = plt.subplots(figsize=(width, 4.0))
    values = [data[n][key] if data[n][key] else [float("nan")] for n in order]
    ax.boxplot(values, labels=order, showfliers=True)
    ax.set_title(title)
    ax.set_ylabel(ylabel)
    if log and all(v > 0 for vs in values for v in vs if v == v):
        ax.set_yscale("log")
    ax.grid(True, axis="y", alpha=0.3)
    plt.setp(ax.get_xticklabels(), rotation=30, ha="right")
    save(fig, key)

fig, ax = plt.subplots(figsize=(width, 4.0))
xs = range(len(order))
solved = [100.0 * sum(data[n]["solved"]) / len(data[n]["solved"]) for n in order]
valid = [100.0 * sum(data[n]["valid"]) / len(data[n]["valid"]) for n in order]
ax.bar([x - 0.2 for x in xs], solved, width=0.4, label="solved (exact)")
ax.bar([x + 0.2 for x in xs], valid, width=0.4, label="valid (collision-free, within limits)")
ax.set_xticks(list(xs))
ax.set_xticklabels(order, rotation=30, ha="right")
ax.set_ylim(0, 105)
ax.set_ylabel("runs [%]")
ax.set_title("Success")
ax.legend(loc="lower right")
ax.grid(True, axis="y", alpha=0.3)
save(fig, "success")
)PY";

std::string tail(const std::string& text, std::size_t n = 2000) {
  return text.size() <= n ? text : "..." + text.substr(text.size() - n);
}

}  // namespace

void buildPlannerArenaDatabase(const std::vector<std::string>& logs, const std::string& dbPath,
                               const PlannerArenaOptions& options) {
  if (logs.empty()) throw std::invalid_argument("buildPlannerArenaDatabase: no log files");
  const fs::path target(dbPath);
  if (target.extension() != ".db") throw std::invalid_argument("database file must end in .db, got '" + dbPath + "'");
  // The converter names the PDF after the database: build both under temporary names, then rename.
  const fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  const std::string stem = "." + target.stem().string() + ".tmp" + std::to_string(::getpid());
  const fs::path tempDb = dir / (stem + ".db");
  const fs::path tempPdf = dir / (stem + ".pdf");
  std::error_code ec;
  fs::remove(tempDb, ec);
  fs::remove(tempPdf, ec);

  std::vector<std::string> argv = {options.converter, "-d", tempDb.string()};
  if (options.pdf_plots) argv.push_back("-p");
  argv.insert(argv.end(), logs.begin(), logs.end());
  const ExternalCommandResult r = runExternalCommand(argv);
  if (r.exit_code != 0 || !fs::exists(tempDb)) {
    fs::remove(tempDb, ec);
    fs::remove(tempPdf, ec);
    throw std::runtime_error(options.converter + " failed (exit code " + std::to_string(r.exit_code) +
                             "):\n" + tail(r.output));
  }
  if (options.pdf_plots && fs::exists(tempPdf)) {
    fs::path pdf = target;
    pdf.replace_extension(".pdf");
    fs::rename(tempPdf, pdf);
  }
  fs::rename(tempDb, target);
}

std::vector<std::string> plotBenchmarkDatabase(const std::string& dbPath, const std::string& prefix) {
  // Debian's python3-matplotlib lives with the system interpreter (a PATH python3 may be another one).
  const std::string python = programAvailable("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
  const ExternalCommandResult r = runExternalCommand({python, "-c", kPlotScript, dbPath, prefix});
  if (r.exit_code != 0) throw std::runtime_error("plotting " + dbPath + " failed:\n" + tail(r.output));
  std::vector<std::string> files;
  std::size_t begin = 0;
  while (begin < r.output.size()) {
    std::size_t end = r.output.find('\n', begin);
    if (end == std::string::npos) end = r.output.size();
    const std::string line = r.output.substr(begin, end - begin);
    if (line.size() > 4 && line.compare(line.size() - 4, 4, ".png") == 0 && fs::exists(line)) files.push_back(line);
    begin = end + 1;
  }
  return files;
}

}  // namespace kinonav
