// `mthrl view`: the replay page of a recorded trace, checked in headless Chromium (Debian's
// `chromium`, which tools/install-deps.sh installs): the page loads without network, draws the
// frame asked for with the ego where the trace has it, and renders to a screenshot. A bad trace
// is one line and exit status 2.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <regex>

#include "mthrl/trace/trace_reader.hpp"
#include "support/host_run.hpp"
#include "support/test_paths.hpp"

namespace mthrl {
namespace {

using ::testing::HasSubstr;
using testing::HostRun;
using testing::read;
using testing::run_host;
using testing::shipped_config;

constexpr bool kAllPlugins = MTHRL_ALL_PLUGINS;
constexpr const char* kChromium = "/usr/bin/chromium";

// A trace of the rule reference (nothing to train): 10 s of IDM + Stanley.
std::filesystem::path recorded_trace() {
  const std::filesystem::path out = testing::scratch_dir("eval") / "out";
  const HostRun eval =
      run_host({"eval", shipped_config("idm_stanley"), "--episodes", "1", "--record", "1", "--out",
                out.string(), "--set", "env.duration=10"});
  EXPECT_EQ(eval.status, 0) << eval.err;
  return out / "traces" / "episode_0.json";
}

// Chromium's DOM after the page has run, in a throw-away profile.
std::string dump_dom(const std::string& url, const std::filesystem::path& scratch) {
  const std::filesystem::path dom = scratch / "dom.html";
  const std::string command = fmt::format(
      "{} --headless --no-sandbox --disable-gpu --user-data-dir={} --virtual-time-budget=2000 "
      "--dump-dom {} >{} 2>/dev/null",
      kChromium, testing::shell_quote((scratch / "profile").string()), testing::shell_quote(url),
      testing::shell_quote(dom.string()));
  EXPECT_EQ(std::system(command.c_str()), 0) << command;
  return read(dom);
}

TEST(View, WritesAPageThatHoldsTheTrace) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  const std::filesystem::path trace = recorded_trace();
  const std::filesystem::path page = testing::scratch_dir("view") / "replay.html";
  const HostRun view = run_host({"view", trace.string(), "-o", page.string()});
  ASSERT_EQ(view.status, 0) << view.err;
  EXPECT_EQ(view.out, page.string() + "\n");
  const std::string html = read(page);
  EXPECT_THAT(html, HasSubstr(read(trace).substr(0, 200)));
  EXPECT_THAT(html, ::testing::Not(HasSubstr("/*mthrl-trace*/")));
  EXPECT_THAT(html, ::testing::Not(HasSubstr("http")));  // nothing to fetch
  // Without -o the page goes beside the trace.
  ASSERT_EQ(run_host({"view", trace.string()}).status, 0);
  EXPECT_TRUE(std::filesystem::exists(std::filesystem::path(trace).replace_extension(".html")));
}

TEST(View, RefusesABadTraceWithOneLine) {
  const std::filesystem::path dir = testing::scratch_dir("bad-trace");
  std::ofstream(dir / "bad.json") << "{\"format\":\"mthrl-trace\",\"version\":7}";
  const HostRun view = run_host({"view", (dir / "bad.json").string()});
  EXPECT_EQ(view.status, 2);
  EXPECT_THAT(view.err, HasSubstr("bad.json.version: version 7, this build reads version 1"));
  EXPECT_EQ(testing::lines(view.err).size(), 1u) << view.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.html"));
  EXPECT_EQ(run_host({"view", (dir / "missing.json").string()}).status, 2);
}

TEST(View, ChromiumDrawsTheEgoWhereTheTraceHasIt) {
  if (!kAllPlugins) GTEST_SKIP() << "needs every plugin";
  ASSERT_TRUE(std::filesystem::exists(kChromium))
      << kChromium << " is missing: tools/install-deps.sh installs Debian's chromium";
  const std::filesystem::path trace = recorded_trace();
  const trace::Trace t = trace::read_trace(trace);
  ASSERT_GT(t.steps.size(), 40u);
  const std::filesystem::path scratch = testing::scratch_dir("chromium");
  const std::filesystem::path page = scratch / "replay.html";
  ASSERT_EQ(run_host({"view", trace.string(), "-o", page.string()}).status, 0);

  // The page reports what it drew in <pre id="state">: frame 40's ego, at the canvas's centre
  // (the camera follows the ego) and at its world position.
  const std::string dom = dump_dom("file://" + page.string() + "#frame=40", scratch);
  std::smatch state;
  ASSERT_TRUE(std::regex_search(dom, state, std::regex(R"(<pre id="state" hidden="">(.*?)</pre>)")))
      << dom.substr(0, 2000);
  const std::string json = state[1];
  EXPECT_THAT(json, HasSubstr("\"frame\":40,"));
  const trace::TraceVehicle& ego = t.steps[40].vehicles[0];
  EXPECT_THAT(json, HasSubstr(fmt::format("\"ego_world\":[{},{}]", ego.x, ego.y)));
  EXPECT_THAT(json, HasSubstr("\"ego_canvas\":[600,"));  // the 1200-pixel canvas's centre
  EXPECT_THAT(dom, HasSubstr("step 41 / " + std::to_string(t.steps.size())));

  // A screenshot of the first frame: a PNG of the window's size.
  const std::filesystem::path png = scratch / "replay.png";
  const std::string command = fmt::format(
      "{} --headless --no-sandbox --disable-gpu --user-data-dir={} --window-size=1600,600 "
      "--screenshot={} {} >/dev/null 2>&1",
      kChromium, testing::shell_quote((scratch / "profile").string()),
      testing::shell_quote(png.string()), testing::shell_quote("file://" + page.string()));
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  const std::string bytes = read(png);
  ASSERT_GT(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(1, 3), "PNG");
  const auto be32 = [&](std::size_t at) {
    return (static_cast<unsigned char>(bytes[at]) << 24) |
           (static_cast<unsigned char>(bytes[at + 1]) << 16) |
           (static_cast<unsigned char>(bytes[at + 2]) << 8) |
           static_cast<unsigned char>(bytes[at + 3]);
  };
  EXPECT_EQ(be32(16), 1600u);  // IHDR width
  EXPECT_EQ(be32(20), 600u);   // and height
}

}  // namespace
}  // namespace mthrl
