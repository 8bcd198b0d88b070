// Sweeps through a real Slurm: the one-node cluster of scripts/slurm-local.sh (started by
// the ctest fixture Slurm.ClusterStarts). A sweep as a job array writes the same bytes as
// the local backend; a task cancelled mid-run is recorded with Slurm's account of it and
// is the only point computed again on the next run; Ctrl-C leaves the job running; a
// collected sweep submits nothing.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <thread>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

std::string output_of(const std::string& cmd) {
  std::string s;
  if (FILE* p = ::popen(cmd.c_str(), "r")) {
    char buf[4096];
    size_t n;
    while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) s.append(buf, n);
    ::pclose(p);
  }
  return s;
}

// The cluster must be up: a test that cannot reach it fails, it never skips.
class SlurmSweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string env = output_of(std::string(COSIM_SLURM_SCRIPT) + " env");
    const std::string conf = env.substr(env.find('=') + 1, env.find('\n') - env.find('=') - 1);
    ::setenv("SLURM_CONF", conf.c_str(), 1);
  }
  void SetUp() override {
    ASSERT_EQ(std::system((std::string(COSIM_SLURM_SCRIPT) + " status >/dev/null").c_str()), 0)
        << "the one-node Slurm is not running: scripts/slurm-local.sh start (as root) failed or was not run";
    dir_ = fs::temp_directory_path() / (std::string("cosim-slurm-") + ::testing::UnitTest::GetInstance()->current_test_info()->name() +
                                        "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  // A sweep file beside the shipped experiments, so `base:` is as a user writes it.
  std::string sweep_file(const std::string& body) {
    const std::string path = std::string("configs/sweeps/.test-slurm-") +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".yaml";
    std::ofstream(path) << "sweep: test\nbase: ../../examples/cabanes2019/cabanes2019.yaml\nreport: {latency: figures.hw.total_ms}\n"
                        << body;
    return path;
  }
  int cosim(const std::string& args, const std::string& err) {
    const std::string cmd = std::string(COSIM_BINARY) + " " + args + " 2>" + (dir_ / err).string();
    return WEXITSTATUS(std::system(cmd.c_str()));
  }
  std::string err(const std::string& name) { return slurp(dir_ / name); }

  fs::path dir_;
};

// Every output but the cache and the Slurm bookkeeping: file -> bytes.
std::map<std::string, std::string> outputs(const fs::path& d) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(d)) {
    const std::string rel = fs::relative(e.path(), d).string();
    if (e.is_regular_file() && rel.rfind("cache", 0) != 0 && rel.rfind("slurm", 0) != 0) files[rel] = slurp(e.path());
  }
  return files;
}

void expect_same_outputs(const fs::path& a, const fs::path& b) {
  const auto x = outputs(a), y = outputs(b);
  EXPECT_GE(x.size(), 4u);  // points.csv, points.jsonl, summary.md, plots
  EXPECT_TRUE(x.count("points.csv") && x.count("plots/latency_vs_lut.png")) << a;
  ASSERT_EQ(x.size(), y.size()) << a << " against " << b;
  for (const auto& [name, bytes] : x) {
    ASSERT_TRUE(y.count(name)) << name;
    EXPECT_TRUE(bytes == y.at(name)) << name << " differs between " << a << " and " << b;
  }
}

std::map<std::string, std::pair<ino_t, long>> cache_files(const fs::path& cache) {
  std::map<std::string, std::pair<ino_t, long>> ids;
  for (const auto& e : fs::directory_iterator(cache)) {
    struct stat st {};
    ::stat(e.path().c_str(), &st);
    ids[e.path().filename().string()] = {st.st_ino, st.st_mtim.tv_nsec};
  }
  return ids;
}

// cosim in a process of its own, stderr to a file.
pid_t start_cosim(const std::vector<std::string>& args, const fs::path& err) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::freopen(err.c_str(), "w", stderr);
    std::vector<char*> argv{const_cast<char*>(COSIM_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(COSIM_BINARY, argv.data());
    ::_exit(127);
  }
  return pid;
}

// Polls until `done` (at most two minutes: a bound, not a timing).
template <typename F>
bool eventually(F done) {
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < give_up) {
    if (done()) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

std::string array_job(const std::string& stderr_text) {
  const std::string key = "as job array ";
  const size_t at = stderr_text.find(key);
  if (at == std::string::npos) return "";
  return stderr_text.substr(at + key.size(), stderr_text.find(' ', at + key.size()) - at - key.size());
}

}  // namespace

// A point that runs, one that faults in its simulated time limit (cached as failed) and
// one that does not fit its device: the same bytes as -j2, and the same exit status.
TEST_F(SlurmSweep, SmallSweepWritesTheSameBytesAsTheLocalBackend) {
  const std::string f = sweep_file(
      "axes:\n  workload.points: [3000]\n"
      "zip:\n  - simulation.time_limit_s: [100, 0.001, 100]\n    platform.device.lut: [53200, 53200, 5000]\n");
  ASSERT_EQ(cosim("sweep " + f + " --out " + (dir_ / "local").string() + " -j2", "local.err"), 1) << err("local.err");
  ASSERT_EQ(cosim("sweep " + f + " --out " + (dir_ / "slurm").string() +
                      " --backend slurm --max-parallel 2 --time 00:10:00 --slurm-arg=--job-name=passed-through "
                      "--slurm-arg=--mem=200M",
                  "slurm.err"),
            1)
      << err("slurm.err");
  const std::string job = array_job(err("slurm.err"));
  EXPECT_EQ(output_of("squeue -h -t all -j " + job + " -o %j,%l | sort -u"), "passed-through,10:00\n");
  EXPECT_NE(err("slurm.err").find("submitted 2 points as job array"), std::string::npos) << err("slurm.err");
  EXPECT_NE(err("slurm.err").find("slurm: 2 done, 0 running, 0 pending, 0 failed of 2"), std::string::npos) << err("slurm.err");
  expect_same_outputs(dir_ / "local", dir_ / "slurm");
  EXPECT_EQ(slurp(dir_ / "local/cache" / cache_files(dir_ / "local/cache").begin()->first),
            slurp(dir_ / "slurm/cache" / cache_files(dir_ / "local/cache").begin()->first));
}

// Submitted without waiting; a collect interrupted by Ctrl-C leaves the job running and
// says how to collect; that collect waits for the job without submitting; and a run after
// a collected one submits nothing.
TEST_F(SlurmSweep, CtrlCLeavesTheJobRunningAndACollectedSweepSubmitsNothing) {
  const std::string f = sweep_file("axes:\n  workload.points: [300000, 2000]\n");
  const std::string out = (dir_ / "o").string();
  const std::string collect = "collect with: cosim sweep " + f + " --out " + out + " --backend slurm";
  ASSERT_EQ(cosim("sweep " + f + " --out " + out + " --backend slurm --max-parallel 1 --no-wait", "submit.err"), 0)
      << err("submit.err");
  EXPECT_NE(err("submit.err").find("slurm: not waiting; " + collect), std::string::npos) << err("submit.err");
  EXPECT_FALSE(fs::exists(dir_ / "o/points.csv"));
  const std::string job = array_job(err("submit.err"));
  ASSERT_FALSE(job.empty()) << err("submit.err");

  const pid_t waiting = start_cosim({"sweep", f, "--out", out, "--backend", "slurm"}, dir_ / "waiting.err");
  ASSERT_TRUE(eventually([&] { return err("waiting.err").find("slurm: 0 done") != std::string::npos; }))
      << err("waiting.err");
  ::kill(waiting, SIGINT);
  int status = 0;
  ::waitpid(waiting, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  EXPECT_NE(err("waiting.err").find("cosim: stopped waiting; job(s) " + job + " keep running in Slurm; " + collect),
            std::string::npos)
      << err("waiting.err");
  EXPECT_NE(output_of("squeue -h -j " + job + " -o %T"), "") << "Ctrl-C cancelled the job";
  EXPECT_FALSE(fs::exists(dir_ / "o/points.csv"));

  ASSERT_EQ(cosim("sweep " + f + " --out " + out + " --backend slurm", "collect.err"), 0) << err("collect.err");
  EXPECT_NE(err("collect.err").find("still in job(s) " + job + "; submitted 0 points\n"), std::string::npos)
      << err("collect.err");
  const auto cache = cache_files(dir_ / "o/cache");
  EXPECT_EQ(cache.size(), 2u);
  const auto before = outputs(dir_ / "o");
  const size_t logs = size_t(std::distance(fs::directory_iterator(dir_ / "o/slurm/logs"), fs::directory_iterator()));
  ASSERT_EQ(cosim("sweep " + f + " --out " + out + " --backend slurm", "again.err"), 0) << err("again.err");
  EXPECT_NE(err("again.err").find("2 cached)\nslurm: submitted 0 points\n"), std::string::npos) << err("again.err");
  EXPECT_EQ(size_t(std::distance(fs::directory_iterator(dir_ / "o/slurm/logs"), fs::directory_iterator())), logs);
  EXPECT_EQ(cache_files(dir_ / "o/cache"), cache);
  EXPECT_TRUE(before == outputs(dir_ / "o"));
}

// Task 1 (point 2, the largest) is cancelled while it runs. The waiting sweep records
// point 2 as failed with Slurm's state and exits 1; the collect that follows submits
// point 2 alone, leaves the others' cache entries untouched, and ends with the bytes of a
// local run.
TEST_F(SlurmSweep, AScancelledTaskIsRecordedAndIsTheOnlyPointRecomputed) {
  const std::string f = sweep_file("axes:\n  workload.points: [2000, 400000, 3000, 4000]\n");
  const std::string out = (dir_ / "o").string();
  const pid_t sweep = start_cosim({"sweep", f, "--out", out, "--backend", "slurm", "--max-parallel", "1"}, dir_ / "sweep.err");
  ASSERT_TRUE(eventually([&] { return !array_job(err("sweep.err")).empty(); })) << err("sweep.err");
  const std::string job = array_job(err("sweep.err"));
  std::string state;
  ASSERT_TRUE(eventually([&] {
    state = output_of("squeue -h -t all -j " + job + "_1 -o %T");
    return state.rfind("RUNNING", 0) == 0 || state.rfind("COMPLETED", 0) == 0;
  }));
  ASSERT_EQ(state.rfind("RUNNING", 0), 0u) << "task 1 was never seen running: " << state;
  ASSERT_EQ(std::system(("scancel " + job + "_1").c_str()), 0);
  int status = 0;
  ::waitpid(sweep, &status, 0);
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 1) << err("sweep.err");
  EXPECT_NE(err("sweep.err").find("3 done, 0 running, 0 pending, 1 failed of 4"), std::string::npos) << err("sweep.err");
  std::ifstream in(dir_ / "o/points.jsonl");
  std::vector<json> recs;
  for (std::string line; std::getline(in, line);) recs.push_back(json::parse(line));
  ASSERT_EQ(recs.size(), 4u);
  EXPECT_EQ(recs[1]["status"], "failed");
  EXPECT_EQ(recs[1]["error"].get<std::string>().rfind("Slurm task " + job + "_1 CANCELLED", 0), 0u) << recs[1]["error"];
  for (size_t k : {0, 2, 3}) EXPECT_EQ(recs[k]["status"], "ok") << k;
  const auto cache = cache_files(dir_ / "o/cache");
  ASSERT_EQ(cache.size(), 3u);  // no entry, partial or whole, of the cancelled point
  for (const auto& [name, id] : cache) EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;

  ASSERT_EQ(cosim("sweep " + f + " --out " + out + " --backend slurm", "collect.err"), 0) << err("collect.err");
  EXPECT_NE(err("collect.err").find("3 cached)\nslurm: submitted 1 points as job array"), std::string::npos)
      << err("collect.err");
  const auto after = cache_files(dir_ / "o/cache");
  EXPECT_EQ(after.size(), 4u);
  for (const auto& [name, id] : cache) EXPECT_EQ(after.at(name), id) << name << " was written again";
  ASSERT_EQ(cosim("sweep " + f + " --out " + (dir_ / "local").string() + " -j2", "local.err"), 0) << err("local.err");
  expect_same_outputs(dir_ / "local", dir_ / "o");
}

// The criterion: 20 points, the same bytes at -j1, -j2 and through Slurm.
TEST_F(SlurmSweep, TwentyPointsAreTheSameBytesAtJ1J2AndThroughSlurm) {
  const std::string f = sweep_file("axes:\n  workload.points: {from: 2000, to: 21000, step: 1000}\n");
  ASSERT_EQ(cosim("sweep " + f + " --out " + (dir_ / "j1").string() + " -j1", "j1.err"), 0) << err("j1.err");
  ASSERT_EQ(cosim("sweep " + f + " --out " + (dir_ / "j2").string() + " -j2", "j2.err"), 0) << err("j2.err");
  ASSERT_EQ(cosim("sweep " + f + " --out " + (dir_ / "slurm").string() + " --backend slurm --partition local", "slurm.err"), 0)
      << err("slurm.err");
  EXPECT_NE(err("slurm.err").find("submitted 20 points as job array"), std::string::npos) << err("slurm.err");
  const std::string csv = slurp(dir_ / "j1/points.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 21);
  expect_same_outputs(dir_ / "j1", dir_ / "j2");
  expect_same_outputs(dir_ / "j1", dir_ / "slurm");
}

TEST_F(SlurmSweep, AnUnknownPartitionIsRefusedBeforeSubmitting) {
  const std::string f = sweep_file("axes:\n  workload.points: [2000]\n");
  EXPECT_EQ(cosim("sweep " + f + " --out " + (dir_ / "o").string() + " --backend slurm --partition nosuch", "p.err"), 2);
  EXPECT_EQ(err("p.err"), "cosim: --partition nosuch: sinfo knows no such partition\n");
  EXPECT_FALSE(fs::exists(dir_ / "o"));
}
