#include "core/csv.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/strings.hpp"

namespace mlf {

namespace {
std::vector<std::string> split_line(const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) {
        const auto a = cell.find_first_not_of(" \t\r\"");
        const auto b = cell.find_last_not_of(" \t\r\"");
        cells.push_back(a == std::string::npos ? std::string{} : cell.substr(a, b - a + 1));
    }
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
}
}  // namespace

bool CsvTable::has_column(const std::string& name) const {
    for (const auto& c : columns)
        if (c == name) return true;
    return false;
}

std::size_t CsvTable::column_index(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i)
        if (columns[i] == name) return i;
    throw InputError(fmt::format("table has no column '{}'{}; its columns are: {}", name,
                                 did_you_mean(name, columns), join(columns, ", ")));
}

std::vector<double> CsvTable::numbers(const std::string& name, const std::string& source) const {
    const std::size_t c = column_index(name);
    std::vector<double> out;
    out.reserve(rows.size());
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const std::string& cell = rows[r][c];
        std::size_t used = 0;
        double x = 0;
        try {
            x = std::stod(cell, &used);
        } catch (...) {
            used = 0;
        }
        if (cell.empty() || used != cell.size() || !std::isfinite(x))
            throw InputError(fmt::format("{}: row {} (line {}), column '{}': '{}' is not a finite number", source,
                                         r + 1, r + 2, name, cell));
        out.push_back(x);
    }
    return out;
}

void CsvTable::add_row(const std::vector<double>& values) {
    std::vector<std::string> row;
    for (double v : values) row.push_back(fmt::format("{}", v));  // shortest text that reads back exactly
    rows.push_back(std::move(row));
}

std::string CsvTable::to_text() const {
    std::string out = join(columns, ",") + "\n";
    for (const auto& row : rows) out += join(row, ",") + "\n";
    return out;
}

CsvTable parse_csv(const std::string& text, const std::string& source) {
    CsvTable t;
    // A UTF-8 byte-order mark (spreadsheet exports write one) is not part of the first column name.
    const bool bom = text.rfind("\xEF\xBB\xBF", 0) == 0;
    std::istringstream in(bom ? text.substr(3) : text);
    std::string line;
    std::size_t line_no = 0;
    while (std::getline(in, line)) {
        ++line_no;
        if (line.find_first_not_of(" \t\r") == std::string::npos || line[line.find_first_not_of(" \t")] == '#')
            continue;
        auto cells = split_line(line);
        if (t.columns.empty()) {
            t.columns = cells;
            continue;
        }
        if (cells.size() != t.columns.size())
            throw InputError(fmt::format("{}: line {} has {} cells but the header has {} columns", source, line_no,
                                         cells.size(), t.columns.size()));
        t.rows.push_back(std::move(cells));
    }
    if (t.columns.empty()) throw InputError(fmt::format("{}: the table is empty (no header row)", source));
    return t;
}

CsvTable read_csv(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw InputError(fmt::format("cannot open table '{}'", file.string()));
    std::stringstream ss;
    ss << in.rdbuf();
    return parse_csv(ss.str(), file.string());
}

void write_csv(const std::filesystem::path& file, const CsvTable& table) { write_file_atomic(file, table.to_text()); }

}  // namespace mlf
