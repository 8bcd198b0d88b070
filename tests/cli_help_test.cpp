// The CLI's conventions, checked rather than printed: every subcommand's --help shows its
// options' defaults, the exit codes and an example; --version names the git revision;
// run --set overrides a config key and refuses a bad one in one line naming the override.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include <nlohmann/json.hpp>

namespace fs = std::filesystem;

namespace {

struct Result {
  int status;
  std::string out, err;
};

// Each test's own files: ctest runs tests in parallel processes.
Result cosim(const std::string& args) {
  const std::string name = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  const fs::path out = fs::temp_directory_path() / ("cosim-help-out-" + name), err = fs::temp_directory_path() / ("cosim-help-err-" + name);
  const std::string cmd = std::string(COSIM_BINARY) + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = WEXITSTATUS(std::system(cmd.c_str()));
  auto slurp = [](const fs::path& p) {
    std::ifstream f(p);
    return std::string(std::istreambuf_iterator<char>(f), {});
  };
  return {status, slurp(out), slurp(err)};
}

size_t lines(const std::string& s) { return size_t(std::count(s.begin(), s.end(), '\n')); }

}  // namespace

TEST(CliHelp, EverySubcommandShowsExitCodesAndAnExample) {
  for (const char* sub : {"run", "reproduce", "sweep", "check", "synth", "kernels", "score", "lidar-server", "edge-server",
                          "esp32-client", "config-reference"}) {
    const Result r = cosim(std::string(sub) + " --help");
    EXPECT_EQ(r.status, 0) << sub;
    for (const char* code : {"Exit status:\n", "\n  0      success\n", "\n  2      bad input", "\n  3      simulation fault",
                             "\n  128+N  stopped by signal N"})
      EXPECT_NE(r.out.find(code), std::string::npos) << sub << ": no '" << code << "' in\n" << r.out;
    const std::string example = "Example:\n  cosim ";
    const size_t at = r.out.find(example);
    ASSERT_NE(at, std::string::npos) << sub << ":\n" << r.out;
    EXPECT_EQ(r.out.compare(at + example.size(), std::strlen(sub), sub), 0) << sub << ": the example runs another subcommand";
    EXPECT_EQ(r.out.find("=[]"), std::string::npos) << sub << ": an empty list shown as a default";
  }
}

TEST(CliHelp, OptionsShowTheirDefaults) {
  // The defaults issue 23 found missing, as CLI11 shows them: TYPE=DEFAULT.
  const std::vector<std::pair<std::string, std::string>> expected = {
      {"check", "--baselines TEXT=" COSIM_SOURCE_DIR "/results/baselines"},
      {"esp32-client", "--lidar TEXT=http://127.0.0.1:8080"},
      {"esp32-client", "--edge TEXT=http://127.0.0.1:8081"},
      {"esp32-client", "--scans INT:INT in [1 - 1073741824]=1000"},
      {"lidar-server", "--pace FLOAT:FLOAT in [0 - 1e+06]=0"},
      {"lidar-server", "--port INT:INT in [0 - 65535]=8080"},
      {"sweep", "-j,--jobs INT:INT in [1 - 256]=1"},
      {"run", "--max-grid-cells UINT:POSITIVE=4194304"},
  };
  for (const auto& [sub, text] : expected) {
    const Result r = cosim(sub + " --help");
    EXPECT_NE(r.out.find(text), std::string::npos) << sub << ": no '" << text << "' in\n" << r.out;
  }
}

TEST(CliHelp, VersionNamesTheGitRevision) {
  const Result r = cosim("--version");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(^cosim \d+\.\d+\.\d+\ngit revision [0-9a-f]{12}(-dirty)?\n)")))
      << r.out;
}

TEST(CliSet, OverridesChangeTheRun) {
  const fs::path out = fs::temp_directory_path() / "cosim-set-run";
  fs::remove_all(out);
  // The config's own: 4096 words through the AXI DMA.
  const Result r = cosim("run configs/experiments/offload.yaml --out " + out.string() +
                         " --set offload.words=1000 --set offload.integration=axis_fifo");
  ASSERT_EQ(r.status, 0) << r.err;
  std::ifstream f(out / "summary.json");
  const auto s = nlohmann::json::parse(f);
  // The EDT's generator makes the largest square grid the words allow: 31 x 31 + 2.
  EXPECT_LE(s["offload"]["words_in"].get<int>(), 1000) << s["offload"].dump();
  EXPECT_GT(s["offload"]["words_in"].get<int>(), 900) << s["offload"].dump();
  EXPECT_EQ(s["offload"]["integration"].get<std::string>(), "axis_fifo") << s["offload"].dump();
}

TEST(CliSet, APlatformKeyGoesIntoTheExperimentsPlatform) {
  const fs::path out = fs::temp_directory_path() / "cosim-set-platform";
  const std::string run = "run configs/experiments/offload.yaml --out " + out.string() + " --set ";
  // Checked by the platform's loader, named by the override: its range, what PG021
  // allows, its keys.
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"platform.axi_dma.stream_width_bits=7", "7 is out of range [8, 1024]"},
      {"platform.axi_dma.stream_width_bits=24", "24 bits: PG021's Stream Data Width is 8, 16, 32, 64, 128, 256, 512 or 1024"},
      {"platform.pl.clokc_mhz=3", "unknown key (did you mean 'clock_mhz'?)"},
  };
  for (const auto& [set, what] : cases) {
    fs::remove_all(out);
    const Result r = cosim(run + set);
    EXPECT_EQ(r.status, 2) << set;
    EXPECT_EQ(r.err, "cosim: --set " + set + ": " + what + "\n");
  }
  fs::remove_all(out);
  EXPECT_EQ(cosim(run + "platform.pl.clock_mhz=150").status, 0);
}

TEST(CliSet, RefusesABadKeyTypeOrRangeInOneLine) {
  const fs::path out = fs::temp_directory_path() / "cosim-set-bad";
  const std::string run = "run configs/experiments/offload.yaml --out " + out.string() + " ";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--set offload.wrds=64", "cosim: --set offload.wrds=64: unknown key (did you mean 'words'?)\n"},
      {"--set ofload.words=64", "cosim: --set ofload.words=64: unknown key (did you mean 'offload'?)\n"},
      {"--set offload.words=many", "cosim: --set offload.words=many: expected an integer, got 'many'\n"},
      {"--set offload.words=0", "cosim: --set offload.words=0: 0 is out of range"},
      {"--set offload.integration=dma",
       "cosim: --set offload.integration=dma: 'dma' is not one of"},
      {"--set offload.words", "cosim: --set offload.words: expected KEY=VALUE"},
      {"--set offload..words=3", "cosim: --set offload..words=3: expected KEY=VALUE"},
  };
  for (const auto& [args, message] : cases) {
    fs::remove_all(out);
    const Result r = cosim(run + args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(r.err.rfind(message, 0), 0u) << args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1u) << args << ": " << r.err;
    EXPECT_FALSE(fs::exists(out / "summary.json")) << args;
  }
}
