#include "workflows/case_schema.hpp"

#include "workflows/drag_compare.hpp"

namespace mlf {

namespace {
void add_output_schema(CaseSchema& schema) {
    TableSpec& t = schema.table("output", "where and how results are written");
    t.key("dir", ValueType::String, "run folder (default runs/<case name>/); --out overrides it");
}
}  // namespace

const CaseSchema& case_schema() {
    static const CaseSchema schema = [] {
        CaseSchema s;
        add_output_schema(s);
        add_compare_schema(s);
        return s;
    }();
    return schema;
}

}  // namespace mlf
