#pragma once
// A polite stop on SIGINT or SIGTERM, for the verbs that run long (`train`, `sweep`): the first
// signal only records itself, and the verb stops at its next safe point (train: after the
// episode, with a checkpoint; sweep: it starts no more runs and passes the signal on to the runs
// under way). A second signal kills as usual.

namespace mthrl::host {

void install_stop_handlers();

// 0 until a stop was asked for; then SIGINT or SIGTERM.
int stop_signal();

// "SIGINT" or "SIGTERM" (or "signal N").
const char* signal_name(int signal);

}  // namespace mthrl::host
