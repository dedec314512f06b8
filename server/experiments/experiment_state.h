// An experiment's life as data: its states and the actions a client may take.
// The server lists the actions allowed now in every experiment's record, as it
// does for sessions, so clients never keep a copy of these rules.
//
//   queued ──(a running slot frees)──▶ running ──(last job)──▶ finished
//   queued/running ──cancel──▶ cancelled ──resume──▶ queued (finished jobs kept)
//   running ──(a job or the preparation fails)──▶ failed ──resume──▶ queued
//   running ──(the server stops)──▶ queued again at the next start
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace curio::server {

enum class ExperimentState { kQueued, kRunning, kFinished, kCancelled, kFailed };
enum class ExperimentAction { kCancel, kResume };

std::string to_string(ExperimentState state);
std::string to_string(ExperimentAction action);
std::optional<ExperimentState> parse_experiment_state(std::string_view text);
std::optional<ExperimentAction> parse_experiment_action(std::string_view text);
const std::vector<ExperimentState>& all_experiment_states();
const std::vector<ExperimentAction>& all_experiment_actions();

std::vector<ExperimentAction> allowed_actions(ExperimentState state);
// Where `action` leads from `state`, or nullopt if it is not allowed there.
std::optional<ExperimentState> next_state(ExperimentState state, ExperimentAction action);
// Why `action` is refused in `state`, naming what is possible.
std::string refusal(ExperimentState state, ExperimentAction action);

}  // namespace curio::server
