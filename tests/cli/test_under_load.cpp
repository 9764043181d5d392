// The same report under load: every limit that can change a verdict counts work, not seconds, so
// `analyze` on an arm whose verdict comes from the corank-1 test (UR5) must write the same JSON,
// byte for byte, alone and with the CPU saturated by busy processes (twice as many as cores).
#define BOOST_TEST_MODULE under_load
#include <sys/wait.h>
#include <unistd.h>

#include <boost/test/unit_test.hpp>
#include <chrono>
#include <csignal>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "tests/support/test_support.hpp"

using namespace singscope::test;

namespace {

const std::string exe = quoted(SINGSCOPE_EXE);

/// Busy child processes, each spinning until killed (or 60 s, a guard against an aborted test).
class Load {
 public:
  explicit Load(unsigned count) {
    for (unsigned i = 0; i < count; ++i) {
      const pid_t pid = ::fork();
      if (pid == 0) {
        ::alarm(60);
        volatile unsigned long spin = 0;
        for (;;) spin = spin + 1;
      }
      if (pid > 0) pids_.push_back(pid);
    }
  }
  ~Load() {
    for (pid_t pid : pids_) ::kill(pid, SIGKILL);
    for (pid_t pid : pids_) ::waitpid(pid, nullptr, 0);
  }
  std::size_t size() const { return pids_.size(); }

 private:
  std::vector<pid_t> pids_;
};

/// Processes running right now (the 4th field of /proc/loadavg, "running/total").
int running_processes() {
  const std::string text = read_file("/proc/loadavg");  // "0.50 0.40 0.30 3/250 1234"
  const auto slash = text.find('/');
  const auto space = text.rfind(' ', slash);
  return std::stoi(text.substr(space + 1, slash - space - 1));
}

}  // namespace

BOOST_AUTO_TEST_CASE(ur5_report_is_byte_identical_alone_and_under_load,
                     *boost::unit_test::timeout(120)) {
  ScratchDir dir("singscope-load");
  const std::string args = exe + " analyze ur5 --format json --samples 2000";
  const SplitResult alone = run_split(args, dir.path());
  BOOST_TEST_REQUIRE(alone.status == 0, alone.err);
  const auto report = nlohmann::json::parse(alone.out);
  // The corank-1 test decides the whole arm (the verdict a wall-clock budget used to turn into
  // undecided on a loaded machine).
  bool corank1 = false;
  for (const auto& g : report["genericity"])
    if (g["part"] == "whole arm (corank-1 test)") {
      corank1 = true;
      BOOST_TEST(g["verdict"] == "non-generic");
    }
  BOOST_TEST(corank1);

  const unsigned cores = std::max(1u, std::thread::hardware_concurrency());
  const Load load(2 * cores);
  BOOST_TEST_REQUIRE(load.size() == 2 * cores);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  // The busy processes are running (the loaded machine is real, not assumed).
  BOOST_TEST(running_processes() >= static_cast<int>(cores));
  for (int run = 0; run < 2; ++run) {
    const SplitResult loaded = run_split(args, dir.path());
    BOOST_TEST(loaded.status == 0, loaded.err);
    BOOST_TEST((loaded.out == alone.out), "run " << run << " under load differs");
  }
}
