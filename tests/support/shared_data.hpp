// The points of a file of ../shared/data/points3 (TESSERA_SHARED_DATA, defined by the test
// target), or none when the folder is not there (the test then skips).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "tessera/io.hpp"

namespace tessera::test {

inline std::vector<double> shared_points3(const std::string& name) {
  const auto path = std::filesystem::path(TESSERA_SHARED_DATA) / "points3" / name;
  if (!std::filesystem::exists(path)) return {};
  ReadOptions options;
  options.dimension = 3;
  return read_points(path.string(), options).coordinates;
}

}  // namespace tessera::test
