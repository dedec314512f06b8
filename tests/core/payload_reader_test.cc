// The payload packing every variable-length data file shares: values back
// exactly (a double's bits, NaN and -0 included), and a read past the end or a
// count larger than what is left is a DataFileError naming the file's kind.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include "core/io/checked_file.h"

namespace curio {
namespace {

std::uint64_t bits_of(double x) {
  std::uint64_t b = 0;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

TEST(PayloadReader, ReadsBackWhatWasAppendedExactly) {
  std::vector<unsigned char> p;
  p.push_back(7);
  append_u16(p, 0xbeef);
  append_u32(p, 0xdeadbeef);
  append_u64(p, 0x0123456789abcdefULL);
  const double values[] = {-0.0, std::nan(""), std::numeric_limits<double>::infinity(), 1e-310, 0.1};
  for (double x : values) append_f64(p, x);
  append_text(p, "#ff00aa");
  append_text(p, "");
  PayloadReader in(p, "test-kind");
  EXPECT_EQ(in.u8(), 7);
  EXPECT_EQ(in.u16(), 0xbeef);
  EXPECT_EQ(in.u32(), 0xdeadbeefu);
  EXPECT_EQ(in.u64(), 0x0123456789abcdefULL);
  for (double x : values) EXPECT_EQ(bits_of(in.f64()), bits_of(x)) << x;
  EXPECT_EQ(in.text(), "#ff00aa");
  EXPECT_EQ(in.text(), "");
  EXPECT_TRUE(in.at_end());
}

TEST(PayloadReader, ReadsPastTheEndAndLyingCountsAreRefused) {
  std::vector<unsigned char> p;
  append_u32(p, 3);  // three items of 8 bytes said, 16 bytes follow
  append_u64(p, 1);
  append_u64(p, 2);
  {
    PayloadReader in(p, "test-kind");
    try {
      in.count(8);
      ADD_FAILURE() << "accepted a count of 3 with room for 2";
    } catch (const DataFileError& e) {
      EXPECT_NE(std::string(e.what()).find("test-kind file: a count of 3 items exceeds"), std::string::npos) << e.what();
    }
  }
  {
    PayloadReader in(p, "test-kind");
    EXPECT_EQ(in.count(4), 3u);  // 4-byte items: room for 4
    EXPECT_EQ(in.u64(), 1u);
    EXPECT_EQ(in.u64(), 2u);
    EXPECT_TRUE(in.at_end());
    EXPECT_THROW(in.u8(), DataFileError);
  }
  std::vector<unsigned char> text;
  append_u32(text, 100);  // a 100-byte text in 2 bytes
  text.push_back('a');
  text.push_back('b');
  PayloadReader in(text, "test-kind");
  EXPECT_THROW(in.text(), DataFileError);
}

}  // namespace
}  // namespace curio
