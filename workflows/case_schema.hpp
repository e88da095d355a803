#pragma once
// The schema of every case file: the stage tables each module contributes, assembled here.
#include "core/case_file.hpp"

namespace mlf {

const CaseSchema& case_schema();

}  // namespace mlf
