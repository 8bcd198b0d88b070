// scripts/calibrate.py --check perturbs each calibrated parameter to take its secant: on
// a copy, never in the tree, where a cosim run beside it would read the perturbed value
// and a killed check would leave it. The check runs here with a stand-in for cosim that
// answers each figure in proportion to its parameter (so the shipped values are the fit)
// and, at every run, hashes the tracked files.
#include <gtest/gtest.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

// One line: a hash of every tracked file's content.
const char* kTreeHash = "git ls-files -z | xargs -0 sha256sum | sha256sum";

std::string tree_hash() {
  FILE* p = popen(kTreeHash, "r");
  std::string s;
  char buf[256];
  while (p && fgets(buf, sizeof buf, p)) s += buf;
  if (p) pclose(p);
  return s;
}

// The untracked files a check would have left in configs/.
std::string calibrate_leftovers() {
  std::string found;
  for (const auto& f : fs::recursive_directory_iterator("configs"))
    if (f.path().filename().string().rfind(".calibrate-", 0) == 0) found += f.path().string() + "\n";
  return found;
}

// `cosim run CONFIG --out OUT`: each calibrated figure, as published times the parameter
// over the tracked file's value, and 0.1 % off (so that the check perturbs every
// parameter, writing its copies), from the platforms CONFIG names; and the tree's hash
// appended to LOG.
const char* kFakeCosim = R"PY(#!/usr/bin/env python3
import json, os, re, subprocess, sys
cfg, out = sys.argv[2], sys.argv[4]
with open(os.environ["FAKE_COSIM_LOG"], "a") as log:
    log.write(subprocess.run(sys.argv[0] + ".hash", shell=True, capture_output=True, text=True).stdout)
target = {}
for name in ("cabanes2019.yaml", "nus2024.yaml"):
    for line in open("configs/published/" + name):
        m = re.match(r"\s+(p[12]\.[a-z0-9_.]+):\s*\{value:\s*([-0-9.e]+)", line)
        if m: target[m.group(1)] = float(m.group(2))
def values(path):
    lines, found = open(path).read().split("\n"), {}
    for i, line in enumerate(lines):
        m = re.match(r"\s+calibrated:\s*(p[12]\.[a-z0-9_.]+)", line)
        if m:
            found[m.group(1)] = float(re.match(r"\s+value:\s*([-0-9.e]+)", lines[i - 1]).group(1))
    return found
figures = {}
for rel in re.findall(r":\s*(\S+\.yaml)", open(cfg).read()):
    mine = values(os.path.join(os.path.dirname(cfg), rel))
    shipped = values(os.path.join("configs/platforms", os.path.basename(rel)))
    for fid, v in mine.items():
        figures[fid[3:]] = 1.001 * target[fid] * v / shipped[fid]
os.makedirs(out)
json.dump({"figures": figures}, open(os.path.join(out, "summary.json"), "w"))
)PY";

}  // namespace

TEST(Calibrate, ACheckLeavesTheTreeAsItWasWhileItRuns) {
  const fs::path dir = fs::temp_directory_path() / "cosim-calibrate-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path fake = dir / "cosim", log = dir / "hashes.txt";
  std::ofstream(fake) << kFakeCosim;
  std::ofstream(fake.string() + ".hash") << "#!/bin/sh\ncd " << fs::current_path().string() << " && " << kTreeHash << "\n";
  fs::permissions(fake, fs::perms::owner_all);
  fs::permissions(fake.string() + ".hash", fs::perms::owner_all);
  const std::string before = tree_hash();
  ASSERT_FALSE(before.empty());
  const std::string cmd = "CALIBRATE_COSIM=" + fake.string() + " FAKE_COSIM_LOG=" + log.string() +
                          " python3 scripts/calibrate.py --check 2>" + (dir / "stderr.txt").string();
  // The figures are off their fit: the check says so (exit 1) after its Newton step.
  EXPECT_EQ(WEXITSTATUS(std::system(cmd.c_str())), 1) << slurp(dir / "stderr.txt");
  EXPECT_NE(slurp(dir / "stderr.txt").find("(+0.100 %), p1.hw.og_ms"), std::string::npos) << slurp(dir / "stderr.txt");
  EXPECT_EQ(tree_hash(), before);
  // Every run saw the tracked files as they were: a plain run a paper, and one a
  // parameter with that parameter perturbed in the copy.
  const std::string during = slurp(log);
  size_t runs = 0;
  for (size_t at = 0; (at = during.find('\n', at)) != std::string::npos; ++at) ++runs;
  EXPECT_GE(runs, 7u);  // p1: 1 + 2 parameters, p2: 1 + 3
  std::string expected;
  for (size_t i = 0; i < runs; ++i) expected += before;
  EXPECT_EQ(during, expected);
  EXPECT_EQ(calibrate_leftovers(), "");
}

// A check killed in the middle of its perturbed run leaves nothing behind in the tree.
TEST(Calibrate, AKilledCheckLeavesTheTreeAsItWas) {
  const fs::path dir = fs::temp_directory_path() / "cosim-calibrate-kill-test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string d = dir.string();
  // The first run answers; the second, the perturbed one, waits to be killed.
  std::ofstream(dir / "cosim") << "#!/bin/sh\nn=$(cat " << d << "/count 2>/dev/null || echo 0); n=$((n+1)); echo $n > " << d
                               << "/count\nif [ $n -ge 2 ]; then echo $$ > " << d << "/sleeper; exec sleep 30; fi\nexec " << d
                               << "/real \"$@\"\n";
  std::ofstream(dir / "real") << kFakeCosim;
  std::ofstream(dir / "real.hash") << "#!/bin/sh\ntrue\n";
  for (const char* f : {"cosim", "real", "real.hash"}) fs::permissions(dir / f, fs::perms::owner_all);
  const std::string before = tree_hash();
  const std::string cmd = "CALIBRATE_COSIM=" + d + "/cosim FAKE_COSIM_LOG=/dev/null python3 scripts/calibrate.py --check "
                          "2>/dev/null & echo $! > " + d + "/pid; wait";
  std::thread check([&] { std::system(cmd.c_str()); });
  for (int i = 0; i < 300 && slurp(dir / "sleeper").empty(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const std::string sleeper = slurp(dir / "sleeper");
  EXPECT_FALSE(sleeper.empty()) << "the perturbed run never started";
  EXPECT_EQ(calibrate_leftovers(), "");  // nor while it runs
  kill(std::stoi(slurp(dir / "pid")), SIGTERM);
  check.join();
  if (!sleeper.empty()) kill(std::stoi(sleeper), SIGKILL);  // where the check left it running
  EXPECT_EQ(tree_hash(), before);
  EXPECT_EQ(calibrate_leftovers(), "");
}
