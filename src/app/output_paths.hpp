#pragma once
// The one rule for every path ergopark writes. An output is never a file ergopark reads (nor a folder
// holding one: --overwrite would delete it), never a device, FIFO or other special file, never an
// existing non-directory where a directory goes; and one process at a time writes an output directory
// (an exclusive lock on it, held until the process ends). Every refusal is exit 2 naming the option,
// before anything is created.
#include <filesystem>
#include <string>
#include <vector>

namespace ergopark::app {

// --out DIR of a new result: refused when it holds anything (stale files of an earlier result would sit
// beside the new ones) unless overwrite; refused, overwrite or not, when it is or holds one of `inputs`,
// or lies inside one that is a folder; with overwrite, when it holds the working directory. Then created, locked, and with overwrite emptied.
void claim_output_directory(const std::filesystem::path& out, bool overwrite,
                            const std::vector<std::filesystem::path>& inputs, const std::string& option = "--out");

// An existing output directory that this process goes on writing (a resume): locked, exit 2 when another
// ergopark holds it.
void lock_output_directory(const std::filesystem::path& out, const std::string& option);

// An output file `option` names: refused when it is one of `inputs` (resolved through symlinks), or
// exists and is not a regular file (a directory, a device such as /dev/full, a FIFO).
void check_output_file(const std::filesystem::path& file, const std::vector<std::filesystem::path>& inputs,
                       const std::string& option);

}  // namespace ergopark::app
