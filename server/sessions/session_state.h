// A session's life as data: its states, the actions a client may take, and
// which action leads from which state to which. The server enforces these
// rules, and lists the actions allowed now in every session's info, so the
// web client never keeps a copy of them.
//
//   created ──start──▶ running ──pause──▶ paused ──resume──▶ running
//   (start only begins a session and resume only continues one, so a script
//   reads from `actions` which of the two a session takes)
//   created/paused/interrupted ──step──▶ paused (one step, then wait)
//   running ──(last step)──▶ finished; any but ended ──stop──▶ finished
//   running ──(server stops)──▶ interrupted ──resume──▶ running
//   any ──(a step fails)──▶ failed
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace curio::server {

enum class SessionState { kCreated, kRunning, kPaused, kFinished, kFailed, kInterrupted };
enum class SessionAction { kStart, kResume, kPause, kStep, kStop };

std::string to_string(SessionState state);
std::string to_string(SessionAction action);
std::optional<SessionState> parse_session_state(std::string_view text);
std::optional<SessionAction> parse_session_action(std::string_view text);
const std::vector<SessionState>& all_session_states();

struct SessionTransition {
  SessionState from;
  SessionAction action;
  SessionState to;
};
// Every transition a client can ask for.
const std::vector<SessionTransition>& session_transitions();

// Where `action` leads from `state`, or nullopt if it is not allowed there.
std::optional<SessionState> next_state(SessionState state, SessionAction action);
std::vector<SessionAction> allowed_actions(SessionState state);
// Why `action` is refused in `state`, naming what is possible.
std::string refusal(SessionState state, SessionAction action);
// finished or failed: nothing more happens to it.
bool has_ended(SessionState state);

}  // namespace curio::server
