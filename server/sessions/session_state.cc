#include "server/sessions/session_state.h"

#include <algorithm>

namespace curio::server {
namespace {

using S = SessionState;
using A = SessionAction;

constexpr std::pair<S, const char*> kStateNames[] = {{S::kCreated, "created"},   {S::kRunning, "running"},
                                                     {S::kPaused, "paused"},     {S::kFinished, "finished"},
                                                     {S::kFailed, "failed"},     {S::kInterrupted, "interrupted"}};
constexpr std::pair<A, const char*> kActionNames[] = {
    {A::kStart, "start"}, {A::kResume, "resume"}, {A::kPause, "pause"}, {A::kStep, "step"}, {A::kStop, "stop"}};

}  // namespace

std::string to_string(SessionState s) {
  for (const auto& [state, name] : kStateNames)
    if (state == s) return name;
  return "?";
}

std::string to_string(SessionAction a) {
  for (const auto& [action, name] : kActionNames)
    if (action == a) return name;
  return "?";
}

std::optional<SessionState> parse_session_state(std::string_view text) {
  for (const auto& [state, name] : kStateNames)
    if (text == name) return state;
  return std::nullopt;
}

std::optional<SessionAction> parse_session_action(std::string_view text) {
  for (const auto& [action, name] : kActionNames)
    if (text == name) return action;
  return std::nullopt;
}

const std::vector<SessionState>& all_session_states() {
  static const std::vector<SessionState> states = [] {
    std::vector<SessionState> out;
    for (const auto& [state, name] : kStateNames) out.push_back(state);
    return out;
  }();
  return states;
}

const std::vector<SessionTransition>& session_transitions() {
  static const std::vector<SessionTransition> rules = {
      {S::kCreated, A::kStart, S::kRunning},      {S::kCreated, A::kStep, S::kPaused},
      {S::kCreated, A::kStop, S::kFinished},
      {S::kRunning, A::kPause, S::kPaused},       {S::kRunning, A::kStop, S::kFinished},
      {S::kPaused, A::kResume, S::kRunning},      {S::kPaused, A::kStep, S::kPaused},
      {S::kPaused, A::kStop, S::kFinished},       {S::kInterrupted, A::kResume, S::kRunning},
      {S::kInterrupted, A::kStep, S::kPaused},    {S::kInterrupted, A::kStop, S::kFinished},
  };
  return rules;
}

std::optional<SessionState> next_state(SessionState state, SessionAction action) {
  for (const auto& t : session_transitions())
    if (t.from == state && t.action == action) return t.to;
  return std::nullopt;
}

std::vector<SessionAction> allowed_actions(SessionState state) {
  std::vector<SessionAction> out;
  for (const auto& t : session_transitions())
    if (t.from == state) out.push_back(t.action);
  return out;
}

std::string refusal(SessionState state, SessionAction action) {
  std::vector<std::string> where;
  for (const auto& t : session_transitions())
    if (t.action == action) where.push_back(to_string(t.from));
  std::string list;
  for (std::size_t i = 0; i < where.size(); ++i) {
    if (i > 0) list.append(i + 1 == where.size() ? " or " : ", ");
    list.append(where[i]);
  }
  std::string now;
  for (const SessionAction a : allowed_actions(state)) {
    if (!now.empty()) now.append(", ");
    now.append(to_string(a));
  }
  // (Appended piece by piece: GCC 12 warns falsely on "literal" + std::string.)
  std::string out = "'";
  out.append(to_string(action)).append("' is for a ").append(list).append(" session; this one is ");
  out.append(to_string(state));
  if (now.empty()) out.append(" and takes no more actions");
  else out.append(" (possible now: ").append(now).append(")");
  return out;
}

bool has_ended(SessionState state) { return state == S::kFinished || state == S::kFailed; }

}  // namespace curio::server
