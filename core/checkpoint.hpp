#pragma once
// Checkpoint files (docs/file_formats.md, "Checkpoints"): an HDF5 file whose root carries the
// kind of state it holds (`checkpoint_kind`, e.g. "dpm"), the version of its layout
// (`checkpoint_version`) and a checksum of every dataset (`checksum`: FNV-1a over the sorted
// dataset paths, shapes and values). A resume or a stage-cache hit verifies all three before it
// trusts the file; a file of another kind or version, or whose data no longer give its checksum,
// is bad input (InputError, exit 2) naming the file.
#include <cstdint>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "core/hdf5_file.hpp"

namespace mlf {

// The layout version each kind of checkpoint is written at (bump it when a reader would need to
// change): "dpm" (dpm/checkpoint.cpp) 1, "lbm" (lbm/campaign.cpp, JSON) 1.
std::int64_t checkpoint_version(const std::string& kind);

// FNV-1a of every dataset below the root (paths sorted), as 16 hex digits.
std::string hdf5_data_checksum(const Hdf5File& f);

// Writes the kind, version and checksum attributes; call after the last dataset is written.
void seal_checkpoint(Hdf5File& f, const std::string& kind, std::int64_t version);

// Throws InputError naming the file when the kind, the version or the checksum do not match.
void verify_checkpoint(const Hdf5File& f, const std::string& kind, std::int64_t version);

// JSON checkpoints (lbm_checkpoint.json): an object {checkpoint_kind, checkpoint_version, checksum,
// points}, the checksum the FNV-1a of the points' compact text. write_ returns the file's text;
// read_ verifies the file as verify_checkpoint does and returns its points.
std::string json_checkpoint_text(const std::string& kind, const nlohmann::json& points);
nlohmann::json read_json_checkpoint(const std::filesystem::path& file, const std::string& kind);

// True for a file a stage cache must verify before a hit counts: an HDF5 checkpoint
// (a file name that contains "checkpoint" and ends in .h5 or .json).
bool is_checkpoint_file(const std::filesystem::path& file);
// Verifies a checkpoint of the kind it records against checkpoint_version(kind).
void verify_checkpoint_file(const std::filesystem::path& file);

}  // namespace mlf
