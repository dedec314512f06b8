// The store never keeps half of anything: an upload is a map entirely or not
// at all, and a start after a crash or a full disk removes what was left behind.
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <thread>

#include "core/io/atomic_file.h"
#include "tests/server/test_store.h"

namespace curio::server {
namespace {

// An upload whose move into the store fails as a full disk makes it fail.
class FailingUpload : public UploadBody {
 public:
  std::uint64_t size() const override { return 100; }
  std::string head(std::size_t) const override { return ""; }
  std::string tail(std::size_t) const override { return ""; }
  std::string bytes() const override { return ""; }
  void move_to(const std::filesystem::path& path) override {
    std::ofstream(path.string() + ".tmp") << "partial";  // as a write cut short would leave it
    throw std::system_error(ENOSPC, std::generic_category(), "cannot write " + path.string());
  }
};

class StoreTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) / ("store-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    open();
  }
  void TearDown() override {
    store_.reset();
    std::filesystem::remove_all(dir_);
  }
  void open() {
    store_.reset();
    store_ = std::make_unique<testing::TestStore>(dir_);
  }
  std::filesystem::path dir_;
  std::unique_ptr<testing::TestStore> store_;
};

TEST_F(StoreTest, AnUploadThatCannotBeWrittenLeavesNoMap) {
  FailingUpload upload;
  EXPECT_THROW(store_->maps.add("full", 10, 10, "PNG", upload), std::runtime_error);
  EXPECT_TRUE(store_->maps.list().empty());  // no phantom map stuck in "extracting"
  EXPECT_TRUE(std::filesystem::is_empty(store_->folder.maps()));
  // The next upload is stored normally.
  auto good = memory_upload("not checked here");
  const MapRecord r = store_->maps.add("ok", 10, 10, "PNG", *good);
  EXPECT_EQ(store_->maps.list().size(), 1u);
  EXPECT_TRUE(std::filesystem::exists(store_->maps.image_path(r.id)));
}

TEST_F(StoreTest, AStartRemovesWhatACrashLeftAndFailsMapsWithoutAnImage) {
  auto a = memory_upload("a"), b = memory_upload("b");
  const MapRecord kept = store_->maps.add("kept", 10, 10, "PNG", *a);
  const MapRecord lost = store_->maps.add("lost", 10, 10, "PNG", *b);
  store_.reset();
  // What a crash or a full disk can leave: temporaries, a folder no record owns,
  // a record whose image is gone, a label file the record does not know of.
  const auto maps = dir_ / "maps";
  std::ofstream(maps / std::to_string(kept.id) / "map.png.tmp") << "half";
  std::ofstream(maps / std::to_string(kept.id) / "labels.img") << "labels";
  std::filesystem::create_directories(maps / "99");
  std::ofstream(maps / "99" / "map.png") << "orphan";
  std::filesystem::remove(maps / std::to_string(lost.id) / "map.png");
  std::filesystem::create_directories(dir_ / "tmp");
  std::ofstream(dir_ / "tmp" / "upload-1-1.tmp") << std::string(1000, 'x');
  std::filesystem::create_directories(dir_ / "sessions" / "7");
  std::ofstream(dir_ / "sessions" / "7" / "summary.json") << "{}";

  open();
  EXPECT_EQ(store_->cleaned, 2u);  // the two temporaries
  EXPECT_FALSE(std::filesystem::exists(maps / std::to_string(kept.id) / "map.png.tmp"));
  EXPECT_TRUE(std::filesystem::is_empty(dir_ / "tmp"));
  EXPECT_FALSE(std::filesystem::exists(maps / "99"));
  EXPECT_FALSE(std::filesystem::exists(dir_ / "sessions" / "7"));  // results of no session
  EXPECT_EQ(store_->maps.get(lost.id)->status, "failed");
  EXPECT_NE(store_->maps.get(lost.id)->error.find("missing"), std::string::npos);
  EXPECT_EQ(store_->maps.get(kept.id)->status, "extracting");
  EXPECT_TRUE(store_->maps.get(kept.id)->has_labels);
}

// A kill while the batch-labelling cache was written (save_checked_file's
// "*.tmp") left the temporary behind for good: cache/ was not cleaned.
TEST_F(StoreTest, AStartRemovesAHalfWrittenCacheEntry) {
  store_.reset();
  const auto entry = dir_ / "cache" / "zb-0123-K4-seed1.labels";
  std::ofstream(entry.string() + ".tmp") << "half";
  std::ofstream(entry) << "whole";
  open();
  EXPECT_EQ(store_->cleaned, 1u);
  EXPECT_FALSE(std::filesystem::exists(entry.string() + ".tmp"));
  EXPECT_TRUE(std::filesystem::exists(entry));  // a finished entry stays
}

TEST_F(StoreTest, LabelsAreReplacedWholeOrNotAtAll) {
  auto image = memory_upload("image");
  const MapRecord r = store_->maps.add("m", 10, 10, "PNG", *image);
  auto first = memory_upload("first labels");
  ASSERT_TRUE(store_->maps.set_labels(r.id, *first));
  FailingUpload broken;
  EXPECT_THROW(store_->maps.set_labels(r.id, broken), std::runtime_error);
  std::ifstream in(store_->maps.labels_path(r.id));
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "first labels");
  auto late = memory_upload("for a deleted map");
  store_->maps.remove(r.id);
  EXPECT_FALSE(store_->maps.set_labels(r.id, *late));
}

TEST(AtomicFile, ReplacesWholeAndNamesTheFileWhenItCannot) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("atomic-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  write_file_atomically(dir / "f", "one");
  write_file_atomically(dir / "f", "two");
  std::ifstream in(dir / "f");
  EXPECT_EQ(std::string(std::istreambuf_iterator<char>(in), {}), "two");
  EXPECT_FALSE(std::filesystem::exists(dir / "f.tmp"));
  try {
    write_file_atomically(dir / "missing-folder" / "f", "x");
    ADD_FAILURE() << "wrote into a folder that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing-folder"), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

// Two writers of one file (two sessions caching the same Z_b at once) once
// shared one temporary name: one renamed the other's away, and the other's
// rename failed with "No such file or directory".
TEST(AtomicFile, TwoWritersOfOneFileBothSucceed) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / ("atomic-two-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::atomic<int> failures{0};
  const auto writer = [&](char c) {
    for (int i = 0; i < 200; ++i) {
      try {
        write_file_atomically(dir / "shared", std::string(4096, c));
      } catch (const std::exception&) {
        ++failures;
      }
    }
  };
  std::thread a(writer, 'a'), b(writer, 'b');
  a.join();
  b.join();
  EXPECT_EQ(failures.load(), 0);
  std::ifstream in(dir / "shared");
  const std::string got(std::istreambuf_iterator<char>(in), {});
  EXPECT_TRUE(got == std::string(4096, 'a') || got == std::string(4096, 'b'));
  for (const auto& e : std::filesystem::directory_iterator(dir)) EXPECT_EQ(e.path().filename(), "shared");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace curio::server
