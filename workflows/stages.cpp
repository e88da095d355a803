#include "workflows/stages.hpp"

#include "workflows/drag_compare.hpp"

namespace mlf {

namespace {
std::vector<Stage> register_builtin_stages() {
    std::vector<Stage> stages;
    stages.push_back({"compare", "drag-law comparison: tables and charts",
                      [](const Case& c, Manifest& m, const RunOptions&) {
                          run_drag_compare(compare_settings_from_case(c.root.table("compare")), m);
                      }});
    return stages;
}
}  // namespace

const std::vector<Stage>& builtin_stages() {
    static const std::vector<Stage> stages = register_builtin_stages();
    return stages;
}

}  // namespace mlf
