// Numbers are never copied by hand: every figure README.md and docs/*.md quote stands
// between markers naming its results file, and scripts/docs-figures.py --check fails when
// one differs from results/ or when a figure id is followed by a number typed by hand.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

namespace fs = std::filesystem;

namespace {

std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  return std::string(std::istreambuf_iterator<char>(f), {});
}

struct Result {
  int status;
  std::string err;
};

Result check(const std::string& files = "") {
  const fs::path err = fs::temp_directory_path() /
                       (std::string("cosim-docs-") + ::testing::UnitTest::GetInstance()->current_test_info()->name());
  const std::string cmd = std::string("python3 ") + COSIM_SOURCE_DIR + "/scripts/docs-figures.py --check " + files +
                          " 2>" + err.string();
  return {WEXITSTATUS(std::system(cmd.c_str())), slurp(err)};
}

fs::path page(const std::string& text) {
  const fs::path p = fs::temp_directory_path() /
                     (std::string("cosim-docs-") + ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".md");
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST(DocsFigures, EveryQuotedFigureIsTheCommittedResult) {
  const Result r = check();
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST(DocsFigures, TheReadmeQuotesTheHeadlineFiguresThroughMarkers) {
  const std::string readme = slurp(fs::path(COSIM_SOURCE_DIR) / "README.md");
  EXPECT_NE(readme.find("<!-- figures-table results/cabanes2019/figures.json"), std::string::npos);
  EXPECT_NE(readme.find("<!-- figures-table results/nus2024/figures.json"), std::string::npos);
  EXPECT_LE(std::count(readme.begin(), readme.end(), '\n'), 220) << "README.md is a front door: at most 220 lines";
}

TEST(DocsFigures, AStaleFigureFailsAndSaysHowToRegenerate) {
  const std::string marker = "<!-- figure results/cabanes2019/figures.json p1.hw.total_ms simulated -->";
  const Result good = check(page("The total: " + marker + "WRONG<!-- /figure -->.\n").string());
  EXPECT_EQ(good.status, 1);
  EXPECT_NE(good.err.find("stale figure"), std::string::npos) << good.err;
  EXPECT_NE(good.err.find("scripts/docs-figures.py"), std::string::npos) << good.err;
  // Regenerated, the same page passes.
  const fs::path p = page("The total: " + marker + "WRONG<!-- /figure -->.\n");
  ASSERT_EQ(std::system(("python3 " + std::string(COSIM_SOURCE_DIR) + "/scripts/docs-figures.py " + p.string()).c_str()), 0);
  EXPECT_EQ(check(p.string()).status, 0) << slurp(p);
  EXPECT_TRUE(std::regex_search(slurp(p), std::regex(marker + R"([0-9.]+ ms<!-- /figure -->)"))) << slurp(p);
}

TEST(DocsFigures, AFigureTypedByHandFails) {
  const Result r = check(page("Our `p1.hw.total_ms` is 233 ms, says a stale copy.\n").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("typed by hand (p1.hw.total_ms 233 ms)"), std::string::npos) << r.err;
}

TEST(DocsFigures, AMarkerNamingNoFigureFails) {
  const Result r = check(page("<!-- figure results/cabanes2019/figures.json p1.no_such simulated -->1<!-- /figure -->\n").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("has no figure p1.no_such"), std::string::npos) << r.err;
}

// Every picture the docs embed and every file they link is there: a renamed plot or a
// moved page breaks a front door silently otherwise.
TEST(DocsLinks, EveryLinkedFileAndEmbeddedPictureExists) {
  const fs::path root(COSIM_SOURCE_DIR);
  std::vector<fs::path> pages = {root / "README.md", root / "results/README.md", root / "CHANGELOG.md"};
  for (const auto& e : fs::directory_iterator(root / "docs"))
    if (e.path().extension() == ".md") pages.push_back(e.path());
  // Markdown's ](target) and HTML's src="target".
  const std::regex link(R"re((?:\]\(|src=")([^)"\s#]+)(#[^)"\s]*)?[)"])re"), fence("```[^]*?```");
  size_t pictures = 0;
  for (const fs::path& page : pages) {
    const std::string text = std::regex_replace(slurp(page), fence, "");
    for (std::sregex_iterator it(text.begin(), text.end(), link), end; it != end; ++it) {
      const std::string target = (*it)[1];
      if (target.rfind("http", 0) == 0 || target.rfind("mailto:", 0) == 0) continue;
      EXPECT_TRUE(fs::exists(page.parent_path() / target)) << page.lexically_relative(root) << ": " << target;
      pictures += fs::path(target).extension() == ".png";
    }
  }
  EXPECT_GE(pictures, 20u) << "results/README.md embeds the results' pictures";
}
