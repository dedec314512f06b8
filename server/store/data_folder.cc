#include "server/store/data_folder.h"

#include <stdexcept>

#include "core/io/atomic_file.h"

namespace curio::server {

namespace fs = std::filesystem;

std::size_t prepare_data_folder(const DataFolder& folder) {
  for (const fs::path& dir :
       {folder.root, folder.maps(), folder.sessions(), folder.cache(), folder.experiments(), folder.scratch()}) {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) throw std::runtime_error("cannot create " + dir.string() + ": " + ec.message());
  }
  // Each removal is checked: one that fails (a read-only folder) names the file.
  std::size_t removed = 0;
  const auto remove = [&removed](const fs::path& path) {
    std::error_code ec;
    const auto n = fs::remove_all(path, ec);
    if (ec) throw std::runtime_error("cannot remove the temporary " + path.string() + ": " + ec.message());
    removed += n;
  };
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(folder.scratch(), ec)) remove(entry.path());
  for (const fs::path& dir : {folder.maps(), folder.sessions(), folder.cache(), folder.experiments()}) {
    for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec)) {
      std::error_code type_ec;
      if (it->is_regular_file(type_ec) && is_temporary_name(it->path())) remove(it->path());
    }
  }
  if (ec) throw std::runtime_error("cannot clean " + folder.root.string() + ": " + ec.message());
  return removed;
}

}  // namespace curio::server
