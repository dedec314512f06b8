#include "core/features/dictionaries.h"

#include <cstring>

#include "core/io/checked_file.h"

namespace curio::features {
namespace {

constexpr const char* kTextonKind = "curio-texton-dictionary";
constexpr const char* kOrbKind = "curio-orb-dictionary";
constexpr std::size_t kMaxCentres = 65535;  // word ids are 16-bit within an extractor

void append_float(std::vector<unsigned char>& out, float f) {
  std::uint32_t u;
  std::memcpy(&u, &f, 4);
  append_u32(out, u);
}

float read_float(const unsigned char* p) {
  const std::uint32_t u = read_u32(p);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

std::string one_line(const std::string& text) {
  std::string s = text.substr(0, 200);
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s.empty() ? "unknown" : s;
}

}  // namespace

EuclideanCentres TextonDictionary::Search::view() const {
  return {static_cast<int>(norms.size()), norms.empty() ? 0 : static_cast<int>(neg2.size() / norms.size()),
          neg2.data(), norms.data()};
}

TextonDictionary::Search TextonDictionary::search() const {
  Search s;
  const int K = size();
  s.neg2.resize(centres.size());
  s.norms.resize(K);
  for (int j = 0; j < K; ++j) {
    float norm = 0;
    for (int d = 0; d < dims; ++d) {
      const float c = centres[static_cast<std::size_t>(j) * dims + d];
      s.neg2[static_cast<std::size_t>(j) * dims + d] = -2.0f * c;
      norm += c * c;
    }
    s.norms[j] = norm;
  }
  return s;
}

void save_texton_dictionary(const std::string& path, const TextonDictionary& d) {
  CheckedFile f;
  f.kind = kTextonKind;
  f.fields = {{"dims", std::to_string(d.dims)},
              {"centres", std::to_string(d.size())},
              {"layout", "float32-le mean[dims] inv_std[dims] centres[centres][dims]"},
              {"provenance", one_line(d.provenance)}};
  for (float x : d.mean) append_float(f.payload, x);
  for (float x : d.inv_std) append_float(f.payload, x);
  for (float x : d.centres) append_float(f.payload, x);
  save_checked_file(path, f);
}

TextonDictionary load_texton_dictionary(const std::string& path) {
  const CheckedFile f = load_checked_file(path, kTextonKind, 1, (2 + kMaxCentres) * 64 * 4);
  TextonDictionary d;
  d.dims = static_cast<int>(f.integer_field("dims", 1, 64));
  const auto K = static_cast<std::size_t>(f.integer_field("centres", 1, kMaxCentres));
  d.provenance = f.field("provenance");
  const std::size_t floats = (2 + K) * d.dims;
  if (f.payload.size() != floats * 4)
    throw DataFileError(std::string(kTextonKind) + " file: payload holds " + std::to_string(f.payload.size()) +
                        " bytes, expected " + std::to_string(floats * 4));
  std::vector<float> all(floats);
  for (std::size_t i = 0; i < floats; ++i) all[i] = read_float(f.payload.data() + 4 * i);
  d.mean.assign(all.begin(), all.begin() + d.dims);
  d.inv_std.assign(all.begin() + d.dims, all.begin() + 2 * d.dims);
  d.centres.assign(all.begin() + 2 * d.dims, all.end());
  return d;
}

void save_orb_dictionary(const std::string& path, const OrbDictionary& d) {
  CheckedFile f;
  f.kind = kOrbKind;
  f.fields = {{"bits", "256"},
              {"centres", std::to_string(d.size())},
              {"layout", "uint64-le words[centres][4]"},
              {"provenance", one_line(d.provenance)}};
  for (const auto& c : d.centres)
    for (std::uint64_t w : c) {
      append_u32(f.payload, static_cast<std::uint32_t>(w));
      append_u32(f.payload, static_cast<std::uint32_t>(w >> 32));
    }
  save_checked_file(path, f);
}

OrbDictionary load_orb_dictionary(const std::string& path) {
  const CheckedFile f = load_checked_file(path, kOrbKind, 1, kMaxCentres * 32);
  if (f.field("bits") != "256") throw DataFileError(std::string(kOrbKind) + " file: only 256-bit descriptors are supported");
  const auto K = static_cast<std::size_t>(f.integer_field("centres", 1, kMaxCentres));
  if (f.payload.size() != K * 32)
    throw DataFileError(std::string(kOrbKind) + " file: payload holds " + std::to_string(f.payload.size()) +
                        " bytes, expected " + std::to_string(K * 32));
  OrbDictionary d;
  d.provenance = f.field("provenance");
  d.centres.resize(K);
  for (std::size_t j = 0; j < K; ++j)
    for (int w = 0; w < 4; ++w) {
      const unsigned char* p = f.payload.data() + 32 * j + 8 * w;
      d.centres[j][w] = static_cast<std::uint64_t>(read_u32(p)) | static_cast<std::uint64_t>(read_u32(p + 4)) << 32;
    }
  return d;
}

}  // namespace curio::features
