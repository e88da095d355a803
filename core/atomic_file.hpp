#pragma once
// Files appear atomically (docs/design.md §5): content goes to a temporary name in the same folder and
// is renamed over the target only when complete, so an interrupted run never leaves a truncated
// file that looks finished.
#include <filesystem>
#include <functional>
#include <string>

namespace mlf {

// Writes `content` to `target` atomically, creating parent folders.
void write_file_atomic(const std::filesystem::path& target, const std::string& content);

// Calls `writer(temporary_path)` and renames the result to `target` if it returns normally;
// on an exception the temporary file is removed and the exception propagates.
void write_atomic(const std::filesystem::path& target,
                  const std::function<void(const std::filesystem::path&)>& writer);

// The temporary name used for `target` (same folder, hidden, process-unique).
std::filesystem::path temporary_path_for(const std::filesystem::path& target);

}  // namespace mlf
