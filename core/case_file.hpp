#pragma once
// Strict TOML case files (docs/design.md §4). A schema names every table and key with its type,
// default, physical range and description; reading a case checks the file against it and
// collects every problem (unknown key with the nearest valid one, wrong type, value out of range,
// missing required key) with file and line, then throws one InputError before any work starts.
// The result is a resolved case with every default filled in, independent of the TOML library.
#include <cstdint>
#include <deque>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace mlf {

// Limits on what a case file may hold, checked before anything else reads it: a value is a name,
// a path or a short expression, never a document.
inline constexpr std::size_t kMaxCaseValueLength = 4096;       // characters of one string value
inline constexpr std::uintmax_t kMaxCaseFileBytes = 4u << 20;  // bytes of a case file

enum class ValueType { Boolean, Integer, Real, String, RealList, IntegerList, StringList };

using CaseValue = std::variant<bool, std::int64_t, double, std::string, std::vector<double>,
                               std::vector<std::int64_t>, std::vector<std::string>>;

std::string to_string(ValueType type);

class KeySpec {
public:
    KeySpec(std::string name, ValueType type, std::string description);

    // The key must be given; it has no default.
    KeySpec& required();
    // The key may be absent and then has no value (CaseTable::has is false); no default.
    KeySpec& optional();
    KeySpec& default_value(CaseValue value);
    KeySpec& units(std::string units);
    KeySpec& min(double bound, bool inclusive = true);
    KeySpec& max(double bound, bool inclusive = true);
    KeySpec& choices(std::vector<std::string> allowed);
    // A list that must hold at least one element.
    KeySpec& non_empty();
    // Extra check on a well-typed value; returns an error message, or "" when the value is fine.
    // Several checks apply in the order given.
    KeySpec& check(std::function<std::string(const CaseValue&)> validator);

    const std::string& name() const { return name_; }
    ValueType type() const { return type_; }
    const std::string& description() const { return description_; }
    const std::string& unit() const { return units_; }
    bool is_required() const { return required_; }
    const std::optional<CaseValue>& fallback() const { return default_; }

    // "" when `value` satisfies range, choices and custom checks; else the reason.
    std::string validate(const CaseValue& value) const;

private:
    std::string name_;
    ValueType type_;
    std::string description_;
    std::string units_;
    bool required_ = false;
    std::optional<CaseValue> default_;
    double min_ = -std::numeric_limits<double>::infinity();
    double max_ = std::numeric_limits<double>::infinity();
    bool min_inclusive_ = true;
    bool max_inclusive_ = true;
    std::vector<std::string> choices_;
    bool non_empty_ = false;
    std::vector<std::function<std::string(const CaseValue&)>> validators_;
};

class TableSpec {
public:
    TableSpec(std::string name, std::string description);

    KeySpec& key(std::string name, ValueType type, std::string description);
    TableSpec& table(std::string name, std::string description);
    // An array of tables ([[name]]), each element checked against the returned spec.
    TableSpec& table_list(std::string name, std::string description);
    // Accept any keys of simple type (model coefficient tables: [dpm.drag_coefficients]).
    TableSpec& open();
    // Only present when the file has it (default for top-level stage tables).
    TableSpec& optional();
    // A key that no longer exists: the reader rejects it and names the new key.
    TableSpec& renamed(std::string old_name, std::string new_name);
    // Adds a table built elsewhere (a binding's spec, core/case_binding.hpp).
    TableSpec& add_table(TableSpec spec);

    const std::string& name() const { return name_; }
    const std::string& description() const { return description_; }
    // Deques: references to keys and sub-tables stay valid while more are declared.
    const std::deque<KeySpec>& keys() const { return keys_; }
    const std::deque<TableSpec>& tables() const { return tables_; }
    const std::deque<TableSpec>& table_lists() const { return table_lists_; }
    // The new name of a renamed key, or nullptr.
    const std::string* renamed_to(const std::string& old_name) const;
    bool is_open() const { return open_; }
    bool is_optional() const { return optional_; }
    std::vector<std::string> member_names() const;

private:
    std::string name_;
    std::string description_;
    std::deque<KeySpec> keys_;
    std::deque<TableSpec> tables_;
    std::deque<TableSpec> table_lists_;
    std::map<std::string, std::string> renamed_;
    bool open_ = false;
    bool optional_ = false;
};

// The whole schema: the top-level tables a case may hold, each optional unless required.
class CaseSchema {
public:
    TableSpec& table(std::string name, std::string description);
    // Adds a top-level table built elsewhere (optional, like every stage table).
    TableSpec& add(TableSpec spec);
    const TableSpec& root() const { return root_; }
    TableSpec& root() { return root_; }

private:
    TableSpec root_{"", "case file"};
};

// A resolved table: every key of the schema with its value (read or default), nested tables.
class CaseTable {
public:
    bool has(const std::string& key) const;
    bool has_table(const std::string& name) const;

    bool boolean(const std::string& key) const;
    std::int64_t integer(const std::string& key) const;
    double real(const std::string& key) const;
    const std::string& string(const std::string& key) const;
    std::vector<double> reals(const std::string& key) const;
    std::vector<std::int64_t> integers(const std::string& key) const;
    const std::vector<std::string>& strings(const std::string& key) const;
    const CaseTable& table(const std::string& name) const;
    const std::vector<CaseTable>& table_list(const std::string& name) const;
    // Source line of a key read from the file (0 for defaults), for later error messages.
    int line(const std::string& key) const;
    // Dotted path of this table ("dpm.gas"), for messages.
    const std::string& path() const { return path_; }

    const std::map<std::string, CaseValue>& values() const { return values_; }
    const std::map<std::string, CaseTable>& tables() const { return tables_; }
    const std::map<std::string, std::vector<CaseTable>>& table_lists() const { return lists_; }

    // Mutators used by the reader and by programs that build a case in code.
    void set(const std::string& key, CaseValue value, int line = 0);
    CaseTable& add_table(const std::string& name);
    CaseTable& add_list_element(const std::string& name);
    // Write access for programs that adjust a resolved case (pipeline hand-offs).
    std::map<std::string, CaseValue>& mutable_values() { return values_; }
    std::map<std::string, CaseTable>& mutable_tables() { return tables_; }
    std::map<std::string, std::vector<CaseTable>>& mutable_table_lists() { return lists_; }
    void set_path(std::string path) { path_ = std::move(path); }

private:
    const CaseValue& value(const std::string& key) const;
    std::string path_;
    std::map<std::string, CaseValue> values_;
    std::map<std::string, int> lines_;
    std::map<std::string, CaseTable> tables_;
    std::map<std::string, std::vector<CaseTable>> lists_;
};

struct Case {
    std::filesystem::path file;
    std::string name;  // file stem: the default run folder is runs/<name>/
    CaseTable root;
};

// Reads and validates; throws InputError naming every problem as "file:line: message".
Case read_case(const std::filesystem::path& file, const CaseSchema& schema);
Case parse_case(const std::string& text, const std::string& source_name, const CaseSchema& schema);

// The resolved case as TOML text (for `mlf check`) and as JSON (for the manifest).
std::string to_toml(const CaseTable& table);
nlohmann::json to_json(const CaseTable& table);

}  // namespace mlf
