// The visual vocabularies: texton centres in the filter bank's normalised
// response space, and binary ORB centres. Both are trained by `curio vocab`
// and stored as checked data files (core/io/checked_file.h).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/features/nearest_centre.h"

namespace curio::features {

struct TextonDictionary {
  int dims = 0;
  std::vector<float> mean, inv_std;  // per dimension: responses are normalised as (x − mean)·inv_std
  std::vector<float> centres;        // K × dims, in normalised space
  std::string provenance;            // where it came from, one line

  int size() const { return dims == 0 ? 0 : static_cast<int>(centres.size() / dims); }
  // Precomputed −2c and ||c||² for the search kernels.
  struct Search {
    std::vector<float> neg2, norms;
    EuclideanCentres view() const;
  };
  Search search() const;
};

using OrbDescriptor = std::array<std::uint64_t, 4>;  // 256 bits

struct OrbDictionary {
  std::vector<OrbDescriptor> centres;
  std::string provenance;
  int size() const { return static_cast<int>(centres.size()); }
};

void save_texton_dictionary(const std::string& path, const TextonDictionary& d);
TextonDictionary load_texton_dictionary(const std::string& path);  // throws DataFileError
void save_orb_dictionary(const std::string& path, const OrbDictionary& d);
OrbDictionary load_orb_dictionary(const std::string& path);  // throws DataFileError

}  // namespace curio::features
