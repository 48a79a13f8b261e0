// `mthrl view TRACE.json [-o OUT.html]`: one self-contained HTML page that replays an episode
// trace of `mthrl eval --record` (docs/traces.md) on a canvas, with play, pause, scrub and speed
// controls. The trace is checked first (trace::read_trace_text), so a malformed or oversized
// one is refused with one line and exit status 2, and the page needs no network.

#include <fmt/format.h>

#include <stdexcept>

#include "mthrl/io/atomic_file.hpp"
#include "mthrl/trace/trace_reader.hpp"
#include "verbs.hpp"
#include "viewer/viewer_page.hpp"

namespace mthrl::host {
namespace {

struct ViewArgs {
  std::string trace;
  std::string out;
};

// The page with `trace` in its script element. '<' can only stand inside JSON strings, where
// \u003c means the same, so the text can never close the element early.
std::string page_with(const std::string& trace) {
  std::string json;
  json.reserve(trace.size());
  for (char c : trace) {
    if (c == '<') {
      json += "\\u003c";
    } else {
      json += c;
    }
  }
  std::string page(viewer_page());
  const std::size_t at = page.find(kTracePlaceholder);
  page.replace(at, kTracePlaceholder.size(), json);
  return page;
}

int view_verb(const ViewArgs& args) {
  std::string trace;
  try {
    trace = trace::read_trace_text(args.trace);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(e.what());  // a bad trace is bad input
  }
  const std::filesystem::path out =
      !args.out.empty() ? std::filesystem::path(args.out)
                        : std::filesystem::path(args.trace).replace_extension(".html");
  write_file_atomically(out, page_with(trace));
  fmt::print("{}\n", out.string());
  return kExitOk;
}

}  // namespace

Handler add_view_verb(CLI::App& app, HostContext& /*context*/) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* verb = app.add_subcommand(
      "view", "Write an HTML page that replays an episode trace (mthrl eval --record)");
  verb->add_option("TRACE", args->trace, "A trace, e.g. RUN_DIR/test/traces/episode_0.json")
      ->required();
  verb->add_option("-o,--out", args->out, "The page to write (default: TRACE with .html)")
      ->type_name("OUT.html");
  return [args] { return view_verb(*args); };
}

}  // namespace mthrl::host
