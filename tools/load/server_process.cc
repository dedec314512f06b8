#include "tools/load/server_process.h"

#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fcntl.h>

#include <chrono>
#include <cstring>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace curio::load {

namespace {

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

ServerProcess::ServerProcess(const std::filesystem::path& binary, const std::vector<std::string>& extra_flags) {
  char pattern[] = "/tmp/curio-load.XXXXXX";
  if (!::mkdtemp(pattern)) throw std::runtime_error("cannot make a temporary folder for the server's data");
  dir_ = pattern;
  const auto out = dir_ / "server.out", err = dir_ / "server.err";
  std::vector<std::string> args = {binary.string(), "--port", "0", "--bind", "127.0.0.1", "--data",
                                   (dir_ / "data").string()};
  args.insert(args.end(), extra_flags.begin(), extra_flags.end());
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int rc = posix_spawn(&pid_, binary.c_str(), &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    pid_ = -1;
    throw std::runtime_error("cannot start " + binary.string() + ": " + std::strerror(rc));
  }
  // Its first line: "curio-server listening on http://127.0.0.1:PORT (data in ...)".
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < deadline) {
    const std::string said = read_all(out);
    const auto at = said.find("listening on http://");
    if (at != std::string::npos && said.find('\n', at) != std::string::npos) {
      std::string problem;
      const auto url_end = said.find(' ', at + 13);
      if (const auto a = parse_loopback_url(said.substr(at + 13, url_end - at - 13), problem)) {
        address_ = *a;
        return;
      }
      throw std::runtime_error("cannot read the server's address: " + problem);
    }
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      pid_ = -1;
      const std::string why = read_all(err);
      std::filesystem::remove_all(dir_);
      throw std::runtime_error("the server exited at start: " + why);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  stop();
  throw std::runtime_error("the server did not start listening within 30 s");
}

ServerProcess::~ServerProcess() { stop(); }

void ServerProcess::kill_now() const {
  if (pid_ > 0) ::kill(pid_, SIGKILL);
}

void ServerProcess::stop() {
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status = 0;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (::waitpid(pid_, &status, WNOHANG) != pid_) {
      if (std::chrono::steady_clock::now() > deadline) {
        ::kill(pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    pid_ = -1;
  }
  if (!dir_.empty()) {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
    dir_.clear();
  }
}

}  // namespace curio::load
