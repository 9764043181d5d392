// `singscope sweep SWEEP.yaml`: one independent analysis per design point, JSON lines in index
// order; `--shard K/N` runs every N-th point so any job runner can split a sweep, and
// `sweep --merge FILE...` joins the shards, checks them and prints the verdict summary.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli/robot_input.hpp"
#include "cli/sweep_curves.hpp"
#include "cli/sweep_merge.hpp"
#include "cli/sweep_plan.hpp"
#include "cli/verbs.hpp"
#include "cli/watchdog.hpp"
#include "singscope/pipeline/pipeline.hpp"
#include "singscope/reports/atomic_write.hpp"
#include "singscope/reports/json_report.hpp"
#include "singscope/reports/sweep_map.hpp"
#include "singscope/symbolic/expression_text.hpp"
#include "singscope/vocabulary/errors.hpp"

namespace singscope::cli {

namespace {

struct SweepCliOptions {
  std::string file;
  std::string output;
  std::string shard;
  std::vector<std::string> merge;
  std::string format = "text";
  std::string map;  ///< --merge: SVG map of a two-parameter sweep
  bool quiet = false;
};

/// An InputError whose diagnostics lack a location, placed at `at` (the sweep file's key that
/// led to it); located ones (inside the DH file) are kept.
InputError located(const InputError& e, const SourceLocation& at, const std::string& prefix) {
  std::vector<Diagnostic> out;
  for (Diagnostic d : e.diagnostics()) {
    if (d.where.file.empty() && !d.where.known()) {
      d.where = at;
      d.message = prefix + d.message;
    }
    out.push_back(std::move(d));
  }
  return InputError(std::move(out));
}

/// Progress on stderr once a sweep has run 2 s: a line redrawn twice a second on a terminal,
/// else (a batch job's log) a line a minute.
class Progress {
 public:
  Progress(std::uint64_t total, bool quiet)
      : total_(total), quiet_(quiet), tty_(isatty(STDERR_FILENO) != 0) {}
  void update(std::uint64_t done) {
    if (quiet_) return;
    const double t = elapsed();
    if (t < 2.0 || t < last_ + (tty_ ? 0.5 : 60.0)) return;
    last_ = t;
    shown_ = true;
    const double rate = static_cast<double>(done) / t;
    const double left = rate > 0 ? static_cast<double>(total_ - done) / rate : 0;
    std::fprintf(stderr, "%ssweep: %llu/%llu points (%.0f%%), %.3g points/s, about %.0f s left%s",
                 tty_ ? "\r" : "", static_cast<unsigned long long>(done),
                 static_cast<unsigned long long>(total_),
                 100.0 * static_cast<double>(done) / static_cast<double>(total_), rate, left,
                 tty_ ? "   " : "\n");
    std::fflush(stderr);
  }
  void finish(std::uint64_t done) {
    if (quiet_ || !shown_) return;
    std::fprintf(stderr, "%ssweep: %llu points in %.1f s (%.3g points/s)\n", tty_ ? "\r" : "",
                 static_cast<unsigned long long>(done), elapsed(),
                 static_cast<double>(done) / elapsed());
  }

 private:
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  std::uint64_t total_;
  bool quiet_, tty_, shown_ = false;
  double last_ = 0;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

/// Runs `work` in a child process and returns what it returned; `what()` names the work in
/// messages. Each design point is analysed in a fresh fork of the same parent state, so its report
/// cannot depend on the points analysed before it in this process (GiNaC's symbol table and
/// caches, libSingular's rings), and a shard's lines equal the single process's byte for byte.
/// The child's InputError, LimitError and other failures are rethrown here; a child ended by its
/// alarm (options.timeout) is a LimitError.
std::string run_in_child(const std::function<std::string()>& what,
                         const std::function<std::string()>& work) {
  std::cout.flush();
  std::fflush(nullptr);
  int fds[2];
  if (::pipe(fds) != 0)
    throw std::runtime_error(std::string("pipe failed: ") + std::strerror(errno));
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    // Tag, then the payload: 'O' the result; 'I' diagnostics as file, line, column, message
    // separated by NUL bytes; 'L' / 'X' a message.
    std::string reply;
    try {
      reply = "O" + work();
    } catch (const InputError& e) {
      reply = "I";
      for (const Diagnostic& d : e.diagnostics())
        reply += d.where.file + '\0' + std::to_string(d.where.line) + '\0' +
                 std::to_string(d.where.column) + '\0' + d.message + '\0';
    } catch (const LimitError& e) {
      reply = std::string("L") + e.what();
    } catch (const std::bad_alloc&) {
      reply = "Lout of memory; try a smaller model or fewer samples";
    } catch (const std::exception& e) {
      reply = std::string("X") + e.what();
    }
    const char* p = reply.data();
    std::size_t left = reply.size();
    while (left > 0) {
      const ssize_t n = ::write(fds[1], p, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) ::_exit(70);
      p += n;
      left -= static_cast<std::size_t>(n);
    }
    ::_exit(0);  // no atexit handlers or static destructors: the parent owns those
  }
  ::close(fds[1]);
  std::string reply;
  char buffer[65536];
  for (;;) {
    const ssize_t n = ::read(fds[0], buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    reply.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status) && WTERMSIG(status) == SIGALRM)
    throw LimitError(what() +
                     ": the analysis did not stop within its time limit (it was in a stage that "
                     "cannot be interrupted); try a larger options.timeout");
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || reply.empty())
    throw std::runtime_error(what() + ": the analysis " +
                             (WIFSIGNALED(status)
                                  ? "ended by signal " + std::to_string(WTERMSIG(status))
                                  : std::string("process failed")));
  const std::string payload = reply.substr(1);
  switch (reply[0]) {
    case 'O':
      return payload;
    case 'L':
      throw LimitError(payload);
    case 'X':
      throw std::runtime_error(payload);
    default:
      break;
  }
  std::vector<Diagnostic> diagnostics;
  std::vector<std::string> fields;
  for (std::size_t at = 0; at < payload.size();) {
    const std::size_t end = payload.find('\0', at);
    fields.push_back(payload.substr(at, end - at));
    at = end == std::string::npos ? payload.size() : end + 1;
  }
  for (std::size_t i = 0; i + 3 < fields.size(); i += 4)
    diagnostics.push_back(
        {SourceLocation{fields[i], std::stoi(fields[i + 1]), std::stoi(fields[i + 2])},
         fields[i + 3]});
  throw InputError(std::move(diagnostics));
}

/// The plan's arm with its task, its axes checked against the arm's parameters.
manipulators::Chain load_sweep_arm(const sweep::Plan& plan) {
  const std::string robot = sweep::resolve_robot(plan);
  manipulators::Chain chain;
  try {
    chain = load_robot(RobotOptions{robot, "", "", ""});
  } catch (const InputError& e) {
    throw located(e, plan.robot_where, "robot: ");
  }
  if (!plan.options.task.empty()) {
    try {
      chain.task = parse_task(plan.options.task);  // not a second load: it would warn twice
    } catch (const InputError& e) {
      throw located(e, plan.options.task_where, "options: ");
    }
  }
  sweep::check_axes(plan, chain);
  return chain;
}

/// The exact curves of `map` from the family analysis of the sweep file's arm with the map's two
/// parameters left without values (the others at the arm's values), run once in a child process
/// without numeric verification.
void add_exact_curves(const std::string& sweep_file, reports::SweepMap& map) {
  const sweep::Plan plan = sweep::load_plan(sweep_file);
  std::vector<std::string> axes;
  std::string listed;
  for (const auto& a : plan.axes) {
    axes.push_back(a.name);
    listed += (listed.empty() ? "" : ", ") + a.name;
  }
  if (axes != std::vector<std::string>{map.x_name, map.y_name})
    throw InputError("the sweep file varies " + listed + "; the merged outputs vary " + map.x_name +
                         ", " + map.y_name + "; expected the sweep file that wrote them",
                     SourceLocation{sweep_file, 0, 0});
  const manipulators::Chain chain = load_sweep_arm(plan);
  pipeline::AnalyzeOptions options;
  options.numeric = false;
  options.threads = 1;
  options.timeout_seconds = plan.options.timeout;
  const std::string family = "the family analysis (" + map.x_name + ", " + map.y_name + " free)";
  const std::string report = run_in_child(
      [&] { return family; },
      [&] {
        if (plan.options.timeout > 0)
          ::alarm(static_cast<unsigned>(
              std::ceil(plan.options.timeout + Watchdog::grace_seconds(plan.options.timeout))));
        manipulators::Chain free = chain;
        for (manipulators::Parameter& p : free.parameters)
          if (p.name == map.x_name || p.name == map.y_name) p.value.reset();
        return reports::render_json(pipeline::analyze(free, options));
      });
  const auto json = nlohmann::ordered_json::parse(report);
  map.curves = sweep::exact_curves(json, map);
  std::string verdicts;
  for (const auto& g : json.at("genericity"))
    verdicts += (verdicts.empty() ? "" : ", ") + g.value("part", std::string()) + ": " +
                g.value("verdict", std::string());
  map.curves_note = "exact curves: " + family + (verdicts.empty() ? "" : "; " + verdicts);
  if (map.curves.empty()) map.curves_note += "; it gives no conditions";
}

std::string read_whole(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError("cannot open sweep output '" + path +
                     "'; expected a file `singscope sweep` wrote");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw InputError("cannot read sweep output '" + path + "'");
  return s.str();
}

int run_merge(const SweepCliOptions& o) {
  if (!o.file.empty() && o.map.empty())
    throw InputError(
        "--merge joins sweep outputs; expected no SWEEP file beside it (except with --map, for "
        "the exact curves)");
  if (!o.shard.empty())
    throw InputError("--merge joins sweep outputs; expected no --shard beside it");
  if (o.format != "text" && o.format != "json")
    throw InputError("--format '" + o.format + "' is not a summary format; expected text or json");
  std::vector<sweep::PointRecord> records;
  std::vector<Diagnostic> problems;
  for (std::size_t f = 0; f < o.merge.size(); ++f) {
    const std::string& file = o.merge[f];
    if (std::find(o.merge.begin(), o.merge.begin() + static_cast<std::ptrdiff_t>(f), file) !=
        o.merge.begin() + static_cast<std::ptrdiff_t>(f)) {
      problems.push_back({SourceLocation{file, 0, 0},
                          "given twice to --merge; expected each shard's output once"});
      continue;
    }
    try {
      for (auto& r : sweep::read_sweep_output(read_whole(file), file))
        records.push_back(std::move(r));
    } catch (const InputError& e) {
      problems.insert(problems.end(), e.diagnostics().begin(), e.diagnostics().end());
    }
  }
  if (!problems.empty()) throw InputError(std::move(problems));
  const auto merged = sweep::merge_records(std::move(records));
  if (!o.output.empty()) {
    std::string text;
    for (const auto& r : merged) text += r.text;
    reports::write_atomically(o.output, text);
  }
  if (!o.map.empty()) {
    reports::SweepMap map = sweep::sweep_map(merged);
    if (!o.file.empty()) add_exact_curves(o.file, map);
    reports::write_atomically(o.map, reports::render_sweep_map_svg(map));
  }
  const auto summary = sweep::summarize(merged);
  std::cout << (o.format == "json" ? sweep::render_summary_json(summary)
                                   : sweep::render_summary_text(summary));
  return 0;
}

int run_sweep(const SweepCliOptions& o) {
  if (o.file.empty())
    throw InputError("sweep needs SWEEP.yaml (or --merge FILE...); see singscope sweep --help");
  if (o.format != "text")
    throw InputError("--format chooses the --merge summary's format; expected it with --merge");
  if (!o.map.empty())
    throw InputError("--map draws merged sweep outputs; expected it with --merge");
  const sweep::Shard shard = o.shard.empty() ? sweep::Shard{} : sweep::parse_shard(o.shard);
  const sweep::Plan plan = sweep::load_plan(o.file);
  const manipulators::Chain chain = load_sweep_arm(plan);

  pipeline::AnalyzeOptions options;
  options.numeric = plan.options.numeric;
  options.samples = plan.options.samples;
  options.seed = plan.options.seed;
  options.threads = plan.options.threads;
  options.timeout_seconds = plan.options.timeout;
  // A stage that cannot stop at the deadline is ended by the alarm a grace period later, as the
  // watchdog of `analyze` does.
  const unsigned alarm_seconds =
      plan.options.timeout > 0
          ? static_cast<unsigned>(
                std::ceil(plan.options.timeout + Watchdog::grace_seconds(plan.options.timeout)))
          : 0;

  const std::uint64_t points = plan.size();
  const std::uint64_t mine = points > shard.k ? (points - shard.k + shard.n - 1) / shard.n : 0;
  Progress progress(mine, o.quiet);
  std::string out;
  std::uint64_t done = 0;
  std::vector<std::uint64_t> partial;  // points whose analysis stopped at the time limit
  for (std::uint64_t i = shard.k; i < points; i += shard.n) {
    // Everything that builds GiNaC expressions for point i happens in the child.
    const auto describe = [&] {
      std::string where;
      const std::vector<GiNaC::ex> values = plan.point(i);
      for (std::size_t j = 0; j < plan.axes.size(); ++j)
        where += (j ? ", " : "") + plan.axes[j].name + " = " + symbolic::to_text(values[j]);
      return "design point " + std::to_string(i) + " (" + where + ")";
    };
    const std::string line = run_in_child(describe, [&] {
      if (alarm_seconds > 0) ::alarm(alarm_seconds);
      const manipulators::Chain design = sweep::design_point(chain, plan, i);
      const std::vector<GiNaC::ex> values = plan.point(i);
      std::vector<std::pair<std::string, std::string>> parameters;
      for (std::size_t j = 0; j < plan.axes.size(); ++j)
        parameters.emplace_back(plan.axes[j].name, symbolic::to_text(values[j]));
      try {
        return sweep::sweep_line(i, points, parameters,
                                 reports::render_json(pipeline::analyze(design, options)));
      } catch (const InputError& e) {
        throw located(e, SourceLocation{plan.file, 0, 0}, describe() + ": ");
      }
    });
    if (!nlohmann::json::parse(line)["report"].value("complete", true)) partial.push_back(i);
    if (o.output.empty()) {
      std::cout << line << std::flush;
    } else {
      out += line;
    }
    progress.update(++done);
  }
  if (!o.output.empty()) reports::write_atomically(o.output, out);
  progress.finish(done);
  if (partial.empty()) return 0;
  std::string list;
  for (std::size_t k = 0; k < partial.size() && k < 10; ++k)
    list += (k ? ", " : "") + std::to_string(partial[k]);
  std::cerr << "error: " << partial.size() << " design point(s) reached the time limit of "
            << plan.options.timeout << " s (index " << list << (partial.size() > 10 ? ", ..." : "")
            << "); their verdicts are undecided; try a larger options.timeout\n";
  return 3;
}

}  // namespace

Verb add_sweep_verb(CLI::App& app) {
  CLI::App* command = app.add_subcommand("sweep",
                                         "design sweep: one analysis per design point of "
                                         "SWEEP.yaml (grid or seeded random), JSON lines in "
                                         "index order; --shard K/N for job runners, --merge to "
                                         "join shards and summarise the verdicts");
  auto o = std::make_shared<SweepCliOptions>();
  command->add_option("SWEEP", o->file,
                      "the sweep file: robot, parameters (grid/values) or random, options");
  command->add_option("-o,--output", o->output,
                      "write the JSON lines (with --merge: the joined lines) to FILE atomically");
  command->add_option("--shard", o->shard,
                      "run only the points with index = K (mod N), 0 <= K < N");
  command
      ->add_option(
          "--merge", o->merge,
          "join sweep outputs (checking every index is there once) and print the verdict summary")
      ->expected(1, -1);
  command->add_option("--format", o->format, "--merge summary format: text or json")
      ->capture_default_str();
  command->add_option(
      "--map", o->map,
      "--merge: draw a two-parameter sweep as an SVG map (verdict per cell) to FILE; with the "
      "SWEEP file also the exact conditions of the family analysis");
  command->add_flag("--quiet", o->quiet, "no progress on stderr");
  return {command, [o] {
            for (const std::string& file : {o->output, o->map})
              if (!file.empty()) reports::check_output_path(file);
            return o->merge.empty() ? run_sweep(*o) : run_merge(*o);
          }};
}

}  // namespace singscope::cli
