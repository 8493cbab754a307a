#pragma once
// Checked access to the files and folders of a dataset.
#include "datasets/common/errors.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace slamfuse::datasets {

/// Throws DatasetError unless `path` is an existing regular file / folder. `what` says what it is.
void require_file(const std::string& path, const std::string& what);
void require_dir(const std::string& path, const std::string& what);
bool is_file(const std::string& path);
bool is_dir(const std::string& path);

/// The bytes of file `path` (`what` it is, for the error when it is missing or unreadable).
std::vector<std::byte> read_bytes(const std::string& path, const std::string& what);

/// Regular files in `dir` whose names end in `ext` (".png"), sorted by name; full paths.
std::vector<std::string> list_files(const std::string& dir, const std::string& ext);
/// Joins path parts with '/'.
std::string join(const std::string& a, const std::string& b);
/// The last component of a folder path, also when it ends in '/' ("a/b/" -> "b").
std::string folder_name(const std::string& path);

} // namespace slamfuse::datasets
