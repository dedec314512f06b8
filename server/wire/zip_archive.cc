#include "server/wire/zip_archive.h"

#include <archive.h>
#include <archive_entry.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <stdexcept>

namespace curio::server {
namespace {

la_ssize_t append(struct archive*, void* out, const void* buffer, size_t length) {
  static_cast<std::string*>(out)->append(static_cast<const char*>(buffer), length);
  return static_cast<la_ssize_t>(length);
}

void check(struct archive* a, int rc, const std::string& doing) {
  if (rc < ARCHIVE_WARN) {
    const char* why = archive_error_string(a);
    throw std::runtime_error("the archive could not be written (" + doing + "): " + (why ? why : "unknown error"));
  }
}

std::string read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw std::runtime_error("the archive could not be written: " + p.string() + " cannot be read");
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::time_t modified_at(const std::filesystem::path& p) {
  std::error_code ec;
  const auto t = std::filesystem::last_write_time(p, ec);
  if (ec) return 0;
  return std::chrono::system_clock::to_time_t(std::chrono::file_clock::to_sys(t));
}

}  // namespace

std::string zip_archive(const std::vector<std::pair<std::string, std::filesystem::path>>& files,
                        const std::string& folder) {
  std::string out;
  const std::unique_ptr<struct archive, decltype(&archive_write_free)> a(archive_write_new(), archive_write_free);
  if (!a) throw std::runtime_error("the archive could not be written: out of memory");
  check(a.get(), archive_write_set_format_zip(a.get()), "zip format");
  check(a.get(), archive_write_set_bytes_per_block(a.get(), 0), "unblocked output");  // no padding after the end
  check(a.get(), archive_write_open(a.get(), &out, nullptr, append, nullptr), "open");
  for (const auto& [name, path] : files) {
    const std::string bytes = read_bytes(path);
    const std::unique_ptr<struct archive_entry, decltype(&archive_entry_free)> e(archive_entry_new(), archive_entry_free);
    archive_entry_set_pathname(e.get(), (folder + "/" + name).c_str());
    archive_entry_set_filetype(e.get(), AE_IFREG);
    archive_entry_set_perm(e.get(), 0644);
    archive_entry_set_size(e.get(), static_cast<la_int64_t>(bytes.size()));
    archive_entry_set_mtime(e.get(), modified_at(path), 0);
    check(a.get(), archive_write_header(a.get(), e.get()), name);
    if (archive_write_data(a.get(), bytes.data(), bytes.size()) != static_cast<la_ssize_t>(bytes.size()))
      check(a.get(), ARCHIVE_FATAL, name);
  }
  check(a.get(), archive_write_close(a.get()), "close");
  return out;
}

}  // namespace curio::server
