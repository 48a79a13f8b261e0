// ResultTable: the exact Markdown, CSV and LaTeX text of a two-row table, escaping, and the files.

#include "mthrl/metrics/result_table.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "support/test_paths.hpp"

namespace mthrl::metrics {
namespace {

// MTHRL-H: two episodes with known means and population stds; PPO: one episode (std 0).
ResultTable two_rows() {
  const std::vector<EpisodeSummary> mthrl_h = {{.tr = 84,
                                                .ds = 12,
                                                .tlc = 8,
                                                .as = 0.010,
                                                .aa = 0.3,
                                                .cdd = 0.06,
                                                .cr_step = 0,
                                                .cr_episode = 0,
                                                .ttc_c = 8,
                                                .ttc_t = 9,
                                                .steps = 1000},
                                               {.tr = 86,
                                                .ds = 13,
                                                .tlc = 9,
                                                .as = 0.014,
                                                .aa = 0.5,
                                                .cdd = 0.08,
                                                .cr_step = 0.002,
                                                .cr_episode = 1,
                                                .ttc_c = 10,
                                                .ttc_t = 10,
                                                .steps = 500}};
  const std::vector<EpisodeSummary> ppo = {{.tr = 68.224,
                                            .ds = 8.87,
                                            .tlc = 1,
                                            .as = 0.086,
                                            .aa = 0.98,
                                            .cdd = 0.22,
                                            .cr_step = 0.0001,
                                            .cr_episode = 0,
                                            .ttc_c = 9.19,
                                            .ttc_t = 9.14,
                                            .steps = 1000}};
  ResultTable table;
  table.add("MTHRL-H", mthrl_h);
  table.add("PPO", ppo);
  return table;
}

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(ResultTableTest, MarkdownIsLaidOutLikeTableTwo) {
  EXPECT_EQ(two_rows().markdown(),
            "| Method | TR | DS [m/s] | TLC | AS [rad] | AA [m/s^2] | CDD [m] | CR_step | "
            "CR_episode | TTC-T [s] | TTC-C [s] |\n"
            "|:---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n"
            "| MTHRL-H | 85.00(1.00) | 12.50(0.50) | 8.50(0.50) | 0.012(0.002) | 0.40(0.10) | "
            "0.07(0.01) | 0.10% | 50.00% | 9.50(0.50) | 9.00(1.00) |\n"
            "| PPO | 68.22(0.00) | 8.87(0.00) | 1.00(0.00) | 0.086(0.000) | 0.98(0.00) | "
            "0.22(0.00) | 0.01% | 0.00% | 9.14(0.00) | 9.19(0.00) |\n");
}

TEST(ResultTableTest, CsvHasTheSameCellsUnderTheCsvNames) {
  EXPECT_EQ(two_rows().csv(),
            "method,TR,DS,TLC,AS,AA,CDD,CR_step,CR_episode,TTC_T,TTC_C\n"
            "MTHRL-H,85.00(1.00),12.50(0.50),8.50(0.50),0.012(0.002),0.40(0.10),0.07(0.01),"
            "0.10%,50.00%,9.50(0.50),9.00(1.00)\n"
            "PPO,68.22(0.00),8.87(0.00),1.00(0.00),0.086(0.000),0.98(0.00),0.22(0.00),0.01%,"
            "0.00%,9.14(0.00),9.19(0.00)\n");
}

TEST(ResultTableTest, LatexHasThePapersGroupedHeader) {
  EXPECT_EQ(two_rows().latex(),
            "% Laid out like Table II of the paper; needs \\usepackage{booktabs,multirow}.\n"
            "\\begin{tabular}{ccccccccccc}\n"
            "\\toprule\n"
            "\\multirow{2}{*}{\\textbf{Method}} & \\textbf{Overall Perf.} & "
            "\\multicolumn{2}{c}{\\textbf{Efficiency}} & "
            "\\multicolumn{3}{c}{\\textbf{Action Consistency}} & "
            "\\multicolumn{4}{c}{\\textbf{Safety}} \\\\\n"
            "\\cmidrule(lr){2-2} \\cmidrule(lr){3-4} \\cmidrule(lr){5-7} \\cmidrule(lr){8-11}\n"
            " & \\textbf{TR} & \\textbf{DS} {[}$m/s${]} & \\textbf{TLC} & \\textbf{AS} {[}$rad${]} "
            "& \\textbf{AA} {[}$m/s^2${]} & \\textbf{CDD} {[}$m${]} & "
            "\\textbf{CR}$_\\mathrm{step}$ & \\textbf{CR}$_\\mathrm{episode}$ & "
            "\\textbf{TTC-T} {[}$s${]} & \\textbf{TTC-C} {[}$s${]} \\\\\n"
            "\\midrule\n"
            "MTHRL-H & 85.00(1.00) & 12.50(0.50) & 8.50(0.50) & 0.012(0.002) & 0.40(0.10) & "
            "0.07(0.01) & 0.10\\% & 50.00\\% & 9.50(0.50) & 9.00(1.00) \\\\\n"
            "PPO & 68.22(0.00) & 8.87(0.00) & 1.00(0.00) & 0.086(0.000) & 0.98(0.00) & "
            "0.22(0.00) & 0.01\\% & 0.00\\% & 9.14(0.00) & 9.19(0.00) \\\\\n"
            "\\bottomrule\n"
            "\\end{tabular}\n");
}

TEST(ResultTableTest, MethodNamesAreEscapedPerFormat) {
  ResultTable table;
  table.add("a|b, \"c\" & d_1 50%", std::vector<EpisodeSummary>{{.steps = 1}});
  EXPECT_NE(table.markdown().find("| a\\|b, \"c\" & d_1 50% |"), std::string::npos);
  EXPECT_NE(table.csv().find("\n\"a|b, \"\"c\"\" & d_1 50%\","), std::string::npos) << table.csv();
  EXPECT_NE(table.latex().find("\na|b, \"c\" \\& d\\_1 50\\% &"), std::string::npos);
}

TEST(ResultTableTest, ValuesThatRoundToZeroPrintWithoutASign) {
  ResultTable table;
  table.add("m", std::vector<EpisodeSummary>{{.tr = -0.004, .ds = -0.006, .steps = 1}});
  EXPECT_NE(table.csv().find("\nm,0.00(0.00),-0.01(0.00),"), std::string::npos) << table.csv();
}

TEST(ResultTableTest, EmptyMethodNameIsAnError) {
  ResultTable table;
  EXPECT_THROW(table.add("", SummaryStats{}), std::invalid_argument);
  EXPECT_TRUE(table.rows().empty());
}

TEST(ResultTableTest, WriteCreatesTheDirectoryAndTheThreeFiles) {
  const std::filesystem::path dir = testing::scratch_dir() / "test";
  const ResultTable table = two_rows();
  table.write(dir);
  EXPECT_EQ(read(dir / "table.md"), table.markdown());
  EXPECT_EQ(read(dir / "table.csv"), table.csv());
  EXPECT_EQ(read(dir / "table.tex"), table.latex());
}

}  // namespace
}  // namespace mthrl::metrics
