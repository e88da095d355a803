#pragma once
// What every KTGF closure declares about itself (the KTGF counterpart of drag::DragLawInfo):
// name, one-line description, convention, validity in words and reference.
#include <string_view>

namespace mlf::ktgf {

struct KtgfModelInfo {
    std::string_view name;
    std::string_view description;
    std::string_view convention;
    std::string_view validity;
    std::string_view reference;
};

}  // namespace mlf::ktgf
