#pragma once
// The schema of every case file: the stage tables each module contributes, assembled here.
#include "core/case_file.hpp"

namespace mlf {

const CaseSchema& case_schema();

// The [output] table.
struct OutputSettings {
    std::string dir;  // run folder; empty: runs/<case name>/
};
OutputSettings output_settings(const CaseTable& output);

}  // namespace mlf
