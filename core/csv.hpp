#pragma once
// Small tables as CSV: a header row of column names, then numeric or text rows. Reading reports
// the row and column of any cell that is not a number.
#include <filesystem>
#include <string>
#include <vector>

namespace mlf {

struct CsvTable {
    std::vector<std::string> columns;
    std::vector<std::vector<std::string>> rows;  // as text, one entry per column

    std::size_t column_index(const std::string& name) const;  // throws InputError if absent
    bool has_column(const std::string& name) const;
    // The column as numbers; throws InputError naming file, row and column for a bad cell.
    std::vector<double> numbers(const std::string& name, const std::string& source = "table") const;
    void add_row(const std::vector<double>& values);
    std::string to_text() const;
};

CsvTable read_csv(const std::filesystem::path& file);
CsvTable parse_csv(const std::string& text, const std::string& source);
void write_csv(const std::filesystem::path& file, const CsvTable& table);  // atomic

}  // namespace mlf
