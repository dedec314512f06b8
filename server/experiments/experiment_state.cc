#include "server/experiments/experiment_state.h"

namespace curio::server {

std::string to_string(ExperimentState state) {
  switch (state) {
    case ExperimentState::kQueued: return "queued";
    case ExperimentState::kRunning: return "running";
    case ExperimentState::kFinished: return "finished";
    case ExperimentState::kCancelled: return "cancelled";
    case ExperimentState::kFailed: return "failed";
  }
  return "failed";
}

std::string to_string(ExperimentAction action) { return action == ExperimentAction::kCancel ? "cancel" : "resume"; }

const std::vector<ExperimentState>& all_experiment_states() {
  static const std::vector<ExperimentState> all = {ExperimentState::kQueued, ExperimentState::kRunning,
                                                   ExperimentState::kFinished, ExperimentState::kCancelled,
                                                   ExperimentState::kFailed};
  return all;
}

const std::vector<ExperimentAction>& all_experiment_actions() {
  static const std::vector<ExperimentAction> all = {ExperimentAction::kCancel, ExperimentAction::kResume};
  return all;
}

std::optional<ExperimentState> parse_experiment_state(std::string_view text) {
  for (const ExperimentState s : all_experiment_states())
    if (to_string(s) == text) return s;
  return std::nullopt;
}

std::optional<ExperimentAction> parse_experiment_action(std::string_view text) {
  for (const ExperimentAction a : all_experiment_actions())
    if (to_string(a) == text) return a;
  return std::nullopt;
}

std::optional<ExperimentState> next_state(ExperimentState state, ExperimentAction action) {
  const bool active = state == ExperimentState::kQueued || state == ExperimentState::kRunning;
  const bool stopped = state == ExperimentState::kCancelled || state == ExperimentState::kFailed;
  if (action == ExperimentAction::kCancel && active) return ExperimentState::kCancelled;
  if (action == ExperimentAction::kResume && stopped) return ExperimentState::kQueued;
  return std::nullopt;
}

std::vector<ExperimentAction> allowed_actions(ExperimentState state) {
  std::vector<ExperimentAction> out;
  for (const ExperimentAction a : all_experiment_actions())
    if (next_state(state, a)) out.push_back(a);
  return out;
}

std::string refusal(ExperimentState state, ExperimentAction action) {
  std::string out = "an experiment that is " + to_string(state) + " cannot " + to_string(action);
  std::string now;
  for (const ExperimentAction a : allowed_actions(state)) now += (now.empty() ? "" : ", ") + to_string(a);
  return out + (now.empty() ? "; it takes no more actions (DELETE removes it)" : "; allowed now: " + now);
}

}  // namespace curio::server
