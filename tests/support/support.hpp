#pragma once
// Helpers shared by the tests: temporary files, the data folder, running tools, streams in memory.
#include <cstddef>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace slamfuse::test {

/// A fresh folder under the build tree, removed at exit of the test process.
std::string temp_dir();
/// The real dataset slices: $SLAM_DATA, else ../shared/data beside the source tree.
std::string data_dir();
/// data_dir() + "/" + FOLDER (a folder or file of the slices, e.g. "tum/rgbd_dataset_freiburg3_teddy").
/// When it is absent the test is skipped: one line names it and where its dataset comes from, and under
/// CTest the process ends with 77 (SKIP_RETURN_CODE); run by hand, the test case fails with that line.
std::string data_dir(std::string_view folder);
/// Skips the test, as data_dir(FOLDER) does, unless every one of these is present.
void require_data(std::initializer_list<std::string_view> folders);
/// Path of a built tool, e.g. bin("slam-convert").
std::string bin(const std::string& tool);

struct Run {
    int exit_code = -1;
    std::string out, err;
};
/// Runs a bash command (stdin from /dev/null), capturing stdout and stderr.
Run sh(const std::string& command);

std::vector<std::byte> read_file(const std::string& path);
void write_file(const std::string& path, const std::vector<std::byte>& bytes);

} // namespace slamfuse::test
