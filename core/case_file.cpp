#include "core/case_file.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <toml++/toml.h>

#include "core/errors.hpp"
#include "core/strings.hpp"

namespace mlf {

std::string to_string(ValueType type) {
    switch (type) {
        case ValueType::Boolean: return "a boolean";
        case ValueType::Integer: return "an integer";
        case ValueType::Real: return "a number";
        case ValueType::String: return "a string";
        case ValueType::RealList: return "an array of numbers";
        case ValueType::IntegerList: return "an array of integers";
        case ValueType::StringList: return "an array of strings";
    }
    return "?";
}

// ---------------------------------------------------------------- KeySpec
KeySpec::KeySpec(std::string name, ValueType type, std::string description)
    : name_(std::move(name)), type_(type), description_(std::move(description)) {}

KeySpec& KeySpec::required() {
    required_ = true;
    default_.reset();
    return *this;
}
KeySpec& KeySpec::optional() {
    required_ = false;
    default_.reset();
    return *this;
}
KeySpec& KeySpec::default_value(CaseValue value) {
    if (type_ == ValueType::Real && std::holds_alternative<std::int64_t>(value))
        value = static_cast<double>(std::get<std::int64_t>(value));
    if (type_ == ValueType::RealList && std::holds_alternative<std::vector<std::int64_t>>(value)) {
        const auto& ints = std::get<std::vector<std::int64_t>>(value);
        value = std::vector<double>(ints.begin(), ints.end());
    }
    default_ = std::move(value);
    return *this;
}
KeySpec& KeySpec::units(std::string units) {
    units_ = std::move(units);
    return *this;
}
KeySpec& KeySpec::min(double bound, bool inclusive) {
    min_ = bound;
    min_inclusive_ = inclusive;
    return *this;
}
KeySpec& KeySpec::non_empty() {
    non_empty_ = true;
    return *this;
}
KeySpec& KeySpec::max(double bound, bool inclusive) {
    max_ = bound;
    max_inclusive_ = inclusive;
    return *this;
}
KeySpec& KeySpec::choices(std::vector<std::string> allowed) {
    choices_ = std::move(allowed);
    return *this;
}
KeySpec& KeySpec::check(std::function<std::string(const CaseValue&)> validator) {
    validators_.push_back(std::move(validator));
    return *this;
}

namespace {
std::string format_number(double x) { return fmt::format("{:g}", x); }
}  // namespace

std::string KeySpec::validate(const CaseValue& value) const {
    auto check_number = [&](double x) -> std::string {
        if (!std::isfinite(x)) return fmt::format("value {} is not finite", x);
        const bool low = min_inclusive_ ? x < min_ : x <= min_;
        const bool high = max_inclusive_ ? x > max_ : x >= max_;
        if (low || high) {
            std::string range = fmt::format("{}{}, {}{}", min_inclusive_ ? "[" : "(", format_number(min_),
                                            format_number(max_), max_inclusive_ ? "]" : ")");
            return fmt::format("value {} is outside the allowed range {}{}", format_number(x), range,
                               units_.empty() ? "" : " " + units_);
        }
        return {};
    };
    auto check_choice = [&](const std::string& s) -> std::string {
        if (s.size() > kMaxCaseValueLength)
            return fmt::format("the value is {} characters long; at most {} are allowed", s.size(), kMaxCaseValueLength);
        if (choices_.empty()) return {};
        for (const auto& c : choices_)
            if (c == s) return {};
        return fmt::format("'{}' is not one of {}{}", s, join(choices_, ", "), did_you_mean(s, choices_));
    };
    std::string problem = std::visit(
        [&](const auto& v) -> std::string {
            using V = std::decay_t<decltype(v)>;
            if constexpr (std::is_same_v<V, double> || std::is_same_v<V, std::int64_t>) {
                return check_number(static_cast<double>(v));
            } else if constexpr (std::is_same_v<V, std::string>) {
                return check_choice(v);
            } else if constexpr (std::is_same_v<V, std::vector<double>> ||
                                 std::is_same_v<V, std::vector<std::int64_t>>) {
                if (non_empty_ && v.empty()) return "the list is empty; give at least one value";
                for (auto x : v)
                    if (auto p = check_number(static_cast<double>(x)); !p.empty()) return p;
                return {};
            } else if constexpr (std::is_same_v<V, std::vector<std::string>>) {
                if (non_empty_ && v.empty())
                    return "the list is empty; give at least one"
                           + (choices_.empty() ? std::string() : " of " + join(choices_, ", "));
                for (const auto& s : v)
                    if (auto p = check_choice(s); !p.empty()) return p;
                return {};
            } else {
                return {};
            }
        },
        value);
    for (const auto& validator : validators_)
        if (problem.empty()) problem = validator(value);
    return problem;
}

// ---------------------------------------------------------------- TableSpec
TableSpec::TableSpec(std::string name, std::string description)
    : name_(std::move(name)), description_(std::move(description)) {}

KeySpec& TableSpec::key(std::string name, ValueType type, std::string description) {
    keys_.emplace_back(std::move(name), type, std::move(description));
    return keys_.back();
}
TableSpec& TableSpec::table(std::string name, std::string description) {
    for (auto& t : tables_)
        if (t.name() == name) return t;
    tables_.emplace_back(std::move(name), std::move(description));
    return tables_.back();
}
TableSpec& TableSpec::table_list(std::string name, std::string description) {
    table_lists_.emplace_back(std::move(name), std::move(description));
    return table_lists_.back();
}
TableSpec& TableSpec::renamed(std::string old_name, std::string new_name) {
    renamed_.insert_or_assign(std::move(old_name), std::move(new_name));
    return *this;
}
const std::string* TableSpec::renamed_to(const std::string& old_name) const {
    auto it = renamed_.find(old_name);
    return it == renamed_.end() ? nullptr : &it->second;
}
TableSpec& TableSpec::add_table(TableSpec spec) {
    for (auto& t : tables_)
        if (t.name() == spec.name()) return t = std::move(spec);
    tables_.push_back(std::move(spec));
    return tables_.back();
}
TableSpec& TableSpec::open() {
    open_ = true;
    return *this;
}
TableSpec& TableSpec::optional() {
    optional_ = true;
    return *this;
}
std::vector<std::string> TableSpec::member_names() const {
    std::vector<std::string> names;
    for (const auto& k : keys_) names.push_back(k.name());
    for (const auto& t : tables_) names.push_back(t.name());
    for (const auto& t : table_lists_) names.push_back(t.name());
    return names;
}

TableSpec& CaseSchema::table(std::string name, std::string description) {
    return root_.table(std::move(name), std::move(description)).optional();
}
TableSpec& CaseSchema::add(TableSpec spec) { return root_.add_table(std::move(spec)).optional(); }

// ---------------------------------------------------------------- CaseTable
bool CaseTable::has(const std::string& key) const { return values_.count(key) > 0; }
bool CaseTable::has_table(const std::string& name) const { return tables_.count(name) > 0; }

const CaseValue& CaseTable::value(const std::string& key) const {
    auto it = values_.find(key);
    if (it == values_.end())
        throw std::logic_error(fmt::format("case key '{}{}' read but not in the schema",
                                           path_.empty() ? "" : path_ + ".", key));
    return it->second;
}
bool CaseTable::boolean(const std::string& key) const { return std::get<bool>(value(key)); }
std::int64_t CaseTable::integer(const std::string& key) const { return std::get<std::int64_t>(value(key)); }
double CaseTable::real(const std::string& key) const {
    const auto& v = value(key);
    if (auto* i = std::get_if<std::int64_t>(&v)) return static_cast<double>(*i);
    return std::get<double>(v);
}
const std::string& CaseTable::string(const std::string& key) const { return std::get<std::string>(value(key)); }
std::vector<double> CaseTable::reals(const std::string& key) const {
    const auto& v = value(key);
    if (auto* i = std::get_if<std::vector<std::int64_t>>(&v)) return {i->begin(), i->end()};
    return std::get<std::vector<double>>(v);
}
std::vector<std::int64_t> CaseTable::integers(const std::string& key) const {
    return std::get<std::vector<std::int64_t>>(value(key));
}
const std::vector<std::string>& CaseTable::strings(const std::string& key) const {
    return std::get<std::vector<std::string>>(value(key));
}
const CaseTable& CaseTable::table(const std::string& name) const {
    auto it = tables_.find(name);
    if (it == tables_.end())
        throw std::logic_error(fmt::format("case table '{}{}' read but absent", path_.empty() ? "" : path_ + ".", name));
    return it->second;
}
const std::vector<CaseTable>& CaseTable::table_list(const std::string& name) const {
    static const std::vector<CaseTable> empty;
    auto it = lists_.find(name);
    return it == lists_.end() ? empty : it->second;
}
int CaseTable::line(const std::string& key) const {
    auto it = lines_.find(key);
    return it == lines_.end() ? 0 : it->second;
}
void CaseTable::set(const std::string& key, CaseValue value, int line) {
    values_.insert_or_assign(key, std::move(value));
    lines_[key] = line;
}
CaseTable& CaseTable::add_table(const std::string& name) {
    CaseTable& t = tables_[name];
    t.set_path(path_.empty() ? name : path_ + "." + name);
    return t;
}
CaseTable& CaseTable::add_list_element(const std::string& name) {
    auto& list = lists_[name];
    list.emplace_back();
    list.back().set_path(fmt::format("{}{}[{}]", path_.empty() ? "" : path_ + ".", name, list.size() - 1));
    return list.back();
}

// ---------------------------------------------------------------- reading
namespace {

struct Reader {
    std::string source;
    std::vector<std::pair<int, std::string>> problems;

    void problem(int line, const std::string& where, const std::string& message) {
        problems.emplace_back(line, fmt::format("{}:{}: '{}': {}", source, line, where, message));
    }

    static int line_of(const toml::node& node) { return static_cast<int>(node.source().begin.line); }

    static std::string dotted(const std::string& path, const std::string& key) {
        return path.empty() ? key : path + "." + key;
    }

    std::optional<CaseValue> convert(const toml::node& node, ValueType type) {
        switch (type) {
            case ValueType::Boolean:
                if (auto v = node.as_boolean()) return CaseValue{v->get()};
                return std::nullopt;
            case ValueType::Integer:
                if (auto v = node.as_integer()) return CaseValue{v->get()};
                return std::nullopt;
            case ValueType::Real:
                if (auto v = node.as_floating_point()) return CaseValue{v->get()};
                if (auto v = node.as_integer()) return CaseValue{static_cast<double>(v->get())};
                return std::nullopt;
            case ValueType::String:
                if (auto v = node.as_string()) return CaseValue{v->get()};
                return std::nullopt;
            case ValueType::RealList: {
                auto arr = node.as_array();
                if (!arr) {  // a single number is accepted as a one-element list
                    if (auto x = convert(node, ValueType::Real)) return CaseValue{std::vector<double>{std::get<double>(*x)}};
                    return std::nullopt;
                }
                std::vector<double> out;
                for (const auto& e : *arr) {
                    auto x = convert(e, ValueType::Real);
                    if (!x) return std::nullopt;
                    out.push_back(std::get<double>(*x));
                }
                return CaseValue{out};
            }
            case ValueType::IntegerList: {
                auto arr = node.as_array();
                if (!arr) {
                    if (auto v = node.as_integer()) return CaseValue{std::vector<std::int64_t>{v->get()}};
                    return std::nullopt;
                }
                std::vector<std::int64_t> out;
                for (const auto& e : *arr) {
                    auto v = e.as_integer();
                    if (!v) return std::nullopt;
                    out.push_back(v->get());
                }
                return CaseValue{out};
            }
            case ValueType::StringList: {
                auto arr = node.as_array();
                if (!arr) {
                    if (auto v = node.as_string()) return CaseValue{std::vector<std::string>{v->get()}};
                    return std::nullopt;
                }
                std::vector<std::string> out;
                for (const auto& e : *arr) {
                    auto v = e.as_string();
                    if (!v) return std::nullopt;
                    out.push_back(v->get());
                }
                return CaseValue{out};
            }
        }
        return std::nullopt;
    }

    static std::optional<CaseValue> convert_open(const toml::node& node) {
        if (auto v = node.as_boolean()) return CaseValue{v->get()};
        if (auto v = node.as_integer()) return CaseValue{static_cast<double>(v->get())};
        if (auto v = node.as_floating_point()) return CaseValue{v->get()};
        if (auto v = node.as_string()) return CaseValue{v->get()};
        return std::nullopt;
    }

    void read_table(const toml::table* in, int table_line, const TableSpec& spec, CaseTable& out) {
        const std::string& path = out.path();
        if (in) {
            for (auto&& [k, node] : *in) {
                const std::string key(k.str());
                const int line = line_of(node);
                if (spec.is_open()) {
                    auto v = convert_open(node);
                    if (!v) problem(line, dotted(path, key), "must be a number, boolean or string");
                    else if (const auto* str = std::get_if<std::string>(&*v); str && str->size() > kMaxCaseValueLength)
                        problem(line, dotted(path, key),
                                fmt::format("the value is {} characters long; at most {} are allowed", str->size(),
                                            kMaxCaseValueLength));
                    else out.set(key, *v, line);
                    continue;
                }
                bool known = false;
                for (const auto& ks : spec.keys()) known = known || ks.name() == key;
                for (const auto& ts : spec.tables()) known = known || ts.name() == key;
                for (const auto& ts : spec.table_lists()) known = known || ts.name() == key;
                if (!known) {
                    if (const std::string* now = spec.renamed_to(key)) {
                        // "[dpm.species] d", without the element index of a table list
                        std::string base = path;
                        if (!base.empty() && base.back() == ']') base.erase(base.rfind('['));
                        const std::string table = base.empty() ? std::string() : "[" + base + "] ";
                        problem(line, dotted(path, key),
                                fmt::format("{}{} was renamed to {}{}", table, key, table, *now));
                        continue;
                    }
                    const auto names = spec.member_names();
                    problem(line, dotted(path, key),
                            fmt::format("unknown key{}{}", did_you_mean(key, names),
                                        names.empty() ? "" : "; valid keys here: " + join(names, ", ")));
                }
            }
        }
        for (const auto& ks : spec.keys()) {
            const toml::node* node = in ? in->get(ks.name()) : nullptr;
            const std::string where = dotted(path, ks.name());
            if (!node) {
                if (ks.is_required()) {
                    problem(table_line, where,
                            fmt::format("required key is missing ({}{}: {})", to_string(ks.type()),
                                        ks.unit().empty() ? "" : ", " + ks.unit(), ks.description()));
                } else if (ks.fallback()) {
                    out.set(ks.name(), *ks.fallback(), 0);
                }
                continue;
            }
            auto value = convert(*node, ks.type());
            if (!value) {
                problem(line_of(*node), where, fmt::format("must be {}", to_string(ks.type())));
                continue;
            }
            if (auto why = ks.validate(*value); !why.empty()) {
                problem(line_of(*node), where, why);
                continue;
            }
            out.set(ks.name(), *value, line_of(*node));
        }
        for (const auto& ts : spec.tables()) {
            const toml::node* node = in ? in->get(ts.name()) : nullptr;
            if (node && !node->is_table()) {
                problem(line_of(*node), dotted(path, ts.name()), "must be a table");
                continue;
            }
            if (!node && ts.is_optional()) continue;
            CaseTable& sub = out.add_table(ts.name());
            read_table(node ? node->as_table() : nullptr, node ? line_of(*node) : table_line, ts, sub);
        }
        for (const auto& ts : spec.table_lists()) {
            const toml::node* node = in ? in->get(ts.name()) : nullptr;
            if (!node) continue;
            const toml::array* arr = node->as_array();
            if (!arr || !arr->is_array_of_tables()) {
                problem(line_of(*node), dotted(path, ts.name()), "must be an array of tables ([[...]])");
                continue;
            }
            for (const auto& e : *arr) {
                CaseTable& sub = out.add_list_element(ts.name());
                read_table(e.as_table(), line_of(e), ts, sub);
            }
        }
    }
};

Case resolve(const toml::table& tbl, const std::string& source, const CaseSchema& schema) {
    Reader reader{source, {}};
    Case c;
    c.file = source;
    c.name = std::filesystem::path(source).stem().string();
    reader.read_table(&tbl, 1, schema.root(), c.root);
    if (!reader.problems.empty()) {
        std::string message = fmt::format("{} problem{} in case file {}:\n", reader.problems.size(),
                                          reader.problems.size() == 1 ? "" : "s", source);
        std::stable_sort(reader.problems.begin(), reader.problems.end(),
                         [](const auto& a, const auto& b) { return a.first < b.first; });
        std::vector<std::string> lines;
        for (const auto& p : reader.problems) lines.push_back(p.second);
        message += join(lines, "\n");
        throw InputError(message);
    }
    return c;
}

}  // namespace

Case parse_case(const std::string& text, const std::string& source_name, const CaseSchema& schema) {
    toml::table tbl;
    try {
        tbl = toml::parse(text, source_name);
    } catch (const toml::parse_error& e) {
        throw InputError(fmt::format("{}:{}:{}: not valid TOML: {}", source_name, e.source().begin.line,
                                     e.source().begin.column, e.description()));
    }
    return resolve(tbl, source_name, schema);
}

namespace {
// The message for a case file too large to read: names the first line holding a value longer
// than any value may be (the usual cause), without parsing the file.
std::string oversized_case_file(const std::filesystem::path& file, std::uintmax_t bytes) {
    std::ifstream in(file, std::ios::binary);
    std::string line, table;
    for (int number = 1; std::getline(in, line); ++number) {
        const auto first = line.find_first_not_of(" \t");
        if (first != std::string::npos && line[first] == '[' && line.size() < 256) {
            const auto close = line.find(']', first);
            table = line.substr(first, close == std::string::npos ? std::string::npos : close - first);
            table.erase(std::remove(table.begin(), table.end(), '['), table.end());
            continue;
        }
        if (line.size() <= kMaxCaseValueLength) continue;
        const auto eq = line.find('=');
        std::string key = line.substr(0, std::min<std::size_t>(eq == std::string::npos ? 0 : eq, 128));
        key.erase(0, key.find_first_not_of(" \t"));
        key.erase(key.find_last_not_of(" \t") + 1);
        return fmt::format("{}:{}: '{}': the value is about {} characters long; at most {} are allowed", file.string(),
                           number, table.empty() ? key : table + "." + key, line.size() - (eq == std::string::npos ? 0 : eq + 1),
                           kMaxCaseValueLength);
    }
    return fmt::format("case file '{}' is {} bytes long; a case file holds at most {} bytes", file.string(), bytes,
                       kMaxCaseFileBytes);
}
}  // namespace

Case read_case(const std::filesystem::path& file, const CaseSchema& schema) {
    if (!std::filesystem::exists(file)) throw InputError(fmt::format("case file '{}' does not exist", file.string()));
    std::error_code ec;
    if (const auto bytes = std::filesystem::file_size(file, ec); !ec && bytes > kMaxCaseFileBytes)
        throw InputError(oversized_case_file(file, bytes));
    toml::table tbl;
    try {
        tbl = toml::parse_file(file.string());
    } catch (const toml::parse_error& e) {
        throw InputError(fmt::format("{}:{}:{}: not valid TOML: {}", file.string(), e.source().begin.line,
                                     e.source().begin.column, e.description()));
    }
    return resolve(tbl, file.string(), schema);
}

// ---------------------------------------------------------------- writing
namespace {

std::string quote(const std::string& s) {
    std::string out = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\') out += '\\';
        out += c;
    }
    return out + "\"";
}

std::string toml_value(const CaseValue& v) {
    return std::visit(
        [](const auto& x) -> std::string {
            using V = std::decay_t<decltype(x)>;
            if constexpr (std::is_same_v<V, bool>) return x ? "true" : "false";
            else if constexpr (std::is_same_v<V, std::int64_t>) return std::to_string(x);
            else if constexpr (std::is_same_v<V, double>) {
                std::string s = fmt::format("{}", x);
                if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
                return s;
            } else if constexpr (std::is_same_v<V, std::string>) return quote(x);
            else {
                std::vector<std::string> parts;
                for (const auto& e : x) {
                    if constexpr (std::is_same_v<std::decay_t<decltype(e)>, std::string>) parts.push_back(quote(e));
                    else parts.push_back(toml_value(CaseValue{e}));
                }
                return "[" + join(parts, ", ") + "]";
            }
        },
        v);
}

void write_toml(const CaseTable& t, const std::string& header, bool list_element, std::ostringstream& os) {
    if (!header.empty()) os << (list_element ? "\n[[" : "\n[") << header << (list_element ? "]]\n" : "]\n");
    for (const auto& [k, v] : t.values()) os << k << " = " << toml_value(v) << "\n";
    for (const auto& [k, sub] : t.tables()) write_toml(sub, header.empty() ? k : header + "." + k, false, os);
    for (const auto& [k, list] : t.table_lists())
        for (const auto& sub : list) write_toml(sub, header.empty() ? k : header + "." + k, true, os);
}

}  // namespace

std::string to_toml(const CaseTable& table) {
    std::ostringstream os;
    write_toml(table, "", false, os);
    std::string s = os.str();
    if (!s.empty() && s.front() == '\n') s.erase(0, 1);
    return s;
}

nlohmann::json to_json(const CaseTable& table) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [k, v] : table.values()) std::visit([&](const auto& x) { j[k] = x; }, v);
    for (const auto& [k, sub] : table.tables()) j[k] = to_json(sub);
    for (const auto& [k, list] : table.table_lists()) {
        j[k] = nlohmann::json::array();
        for (const auto& sub : list) j[k].push_back(to_json(sub));
    }
    return j;
}

}  // namespace mlf
