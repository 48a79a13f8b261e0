// The config examples of the documentation validate, so a reader can copy them as they are.
//
// Which blocks: every fenced block opened by ```yaml (or ```yml) in every Markdown file of the
// source tree (README.md, docs/, configs/, plugins/, ...; build trees and dot-directories are
// skipped) is a complete config. Show a partial one (a single key, a section without its
// plugin) in a ```text block instead.
//
// Where it lives: a first line `# file: configs/NAME.yaml` says where the example belongs,
// relative to the repository root, and its `include:` paths are relative to that place, as in
// the checkout. Without it the block is placed at configs/doc_example.yaml. Each block is written
// there in a scratch copy of configs/ and checked with `mthrl validate` (a sweep file, placed in
// configs/sweeps/, with `mthrl sweep FILE --list`); a failure names the Markdown file and line.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <sstream>

#include "support/host_run.hpp"
#include "support/test_paths.hpp"

namespace mthrl {
namespace {

namespace fs = std::filesystem;
using testing::run_host;

struct YamlBlock {
  int line = 0;        // 1-based line of the block's first line in its Markdown file
  std::string target;  // where it belongs, relative to the repository root
  std::string text;
};

constexpr const char* kDefaultTarget = "configs/doc_example.yaml";

std::vector<YamlBlock> yaml_blocks(const std::string& markdown) {
  static const std::regex open(R"(\s*```ya?ml\s*)");
  static const std::regex close(R"(\s*```\s*)");
  static const std::regex file_line(R"(#\s*file:\s*(\S+)\s*)");
  std::vector<YamlBlock> blocks;
  std::istringstream in(markdown);
  std::string line;
  YamlBlock* block = nullptr;
  for (int number = 1; std::getline(in, line); ++number) {
    if (block == nullptr) {
      if (std::regex_match(line, open)) {
        block = &blocks.emplace_back(
            YamlBlock{.line = number + 1, .target = kDefaultTarget, .text = ""});
      }
    } else if (std::regex_match(line, close)) {
      block = nullptr;
    } else {
      std::smatch target;
      if (block->text.empty() && std::regex_match(line, target, file_line)) {
        block->target = target[1];
      }
      block->text += line + "\n";
    }
  }
  return blocks;
}

// The Markdown files of the source tree, without build trees (a CMakeCache.txt) and dot-dirs.
std::vector<fs::path> markdown_files(const fs::path& root) {
  std::vector<fs::path> files;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    const fs::path& path = it->path();
    if (it->is_directory() &&
        (path.filename().string().starts_with(".") || fs::exists(path / "CMakeCache.txt"))) {
      it.disable_recursion_pending();
    } else if (it->is_regular_file() && path.extension() == ".md") {
      files.push_back(path);
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

// Writes the block at its place below `root` (a copy of configs/ is there) and runs
// `mthrl validate` on it; the position `FILE:LINE:` in the host's message becomes one in the
// Markdown file `where`.
testing::HostRun validate_block(const YamlBlock& block, const fs::path& root,
                                const std::string& where) {
  const fs::path written = testing::write_file(root / block.target, block.text);
  // A sweep file is checked by planning it: every run validates, nothing runs.
  testing::HostRun run =
      fs::path(block.target).parent_path() == "configs/sweeps"
          ? run_host({"sweep", written.string(), "--list", "--out", (root / "sweep").string()})
          : run_host({"validate", written.string()});
  const std::string prefix = written.string() + ":";
  const std::size_t at = run.err.find(prefix);
  if (at != std::string::npos) {
    std::size_t digits = 0;
    const int line = std::stoi(run.err.substr(at + prefix.size()), &digits);
    run.err.replace(at, prefix.size() + digits,
                    where + ":" + std::to_string(block.line - 1 + line));
  }
  return run;
}

// A scratch copy of the repository's configs/, so that examples can include shipped files.
fs::path scratch_repository() {
  const fs::path root = testing::scratch_dir("repository");
  fs::copy(fs::path(MTHRL_SOURCE_DIR) / "configs", root / "configs", fs::copy_options::recursive);
  return root;
}

constexpr bool kAllPlugins = MTHRL_ALL_PLUGINS;

TEST(DocExamples, EveryYamlBlockOfTheDocsValidates) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin; this build has MTHRL_ONLY_PLUGINS";
  const fs::path source(MTHRL_SOURCE_DIR);
  const fs::path root = scratch_repository();
  int checked = 0;
  for (const fs::path& file : markdown_files(source)) {
    const std::string where = fs::relative(file, source).string();
    for (const YamlBlock& block : yaml_blocks(testing::read(file))) {
      EXPECT_TRUE(fs::path(block.target).is_relative() && !block.target.starts_with(".."))
          << where << ":" << block.line << ": `# file:` must name a path inside the repository";
      const testing::HostRun run = validate_block(block, root, where);
      EXPECT_EQ(run.status, 0) << where << ":" << block.line
                               << ": this ```yaml block does not validate: " << run.err;
      ++checked;
    }
  }
  // README.md, docs/configuration.md and the highway plugin's README have one each.
  EXPECT_GE(checked, 3);
}

TEST(DocExamples, BlocksAreFoundWithTheirLineAndPlace) {
  const std::string markdown =
      "# Title\n"
      "```yaml\n"
      "env: {plugin: highway}\n"
      "```\n"
      "```text\n"
      "lanes: 4\n"
      "```\n"
      "  ```yml\n"
      "# file: configs/mine.yaml\n"
      "include: envs/highway_paper.yaml\n"
      "  ```\n";
  const std::vector<YamlBlock> blocks = yaml_blocks(markdown);
  ASSERT_EQ(blocks.size(), 2u);
  EXPECT_EQ(blocks[0].line, 3);
  EXPECT_EQ(blocks[0].target, kDefaultTarget);
  EXPECT_EQ(blocks[0].text, "env: {plugin: highway}\n");
  EXPECT_EQ(blocks[1].line, 9);
  EXPECT_EQ(blocks[1].target, "configs/mine.yaml");
  EXPECT_EQ(blocks[1].text, "# file: configs/mine.yaml\ninclude: envs/highway_paper.yaml\n");
}

TEST(DocExamples, ABadBlockIsReportedAtItsMarkdownLine) {
  if (!kAllPlugins) GTEST_SKIP() << "needs the highway plugin";
  const std::vector<YamlBlock> blocks = yaml_blocks(
      "text\n"
      "```yaml\n"
      "# file: configs/bad.yaml\n"
      "env:\n"
      "  plugin: highway\n"
      "  lanez: 3\n"
      "```\n");
  ASSERT_EQ(blocks.size(), 1u);
  const testing::HostRun run = validate_block(blocks[0], scratch_repository(), "GUIDE.md");
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(run.err,
            "mthrl: config error: GUIDE.md:6:3: env.lanez: unknown key for env plugin 'highway'; "
            "did you mean 'lanes'?\n");
}

}  // namespace
}  // namespace mthrl
