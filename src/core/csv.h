// csv.h: RFC 4180 tables, the one way rheodem writes and splits CSV (docs/outputs.md "Tables").
// A field that holds a comma, a double quote, CR or LF is written in double quotes with its inner
// quotes doubled; every other field is written as it is. Lines end with LF; there are no comment
// lines. pandas.read_csv and numpy.genfromtxt(names=True) read such a file with their defaults.
#pragma once

#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace rheo {

// The field as RFC 4180 writes it (quoted only where it must be).
std::string csv_field(std::string_view text);

// The fields quoted and joined with commas, with the line end: one record.
std::string csv_row(const std::vector<std::string>& fields);
std::string csv_row(std::initializer_list<std::string_view> fields);

// Builds a record field by field: add() quotes a text where it must; add_raw() appends a field
// that needs no quoting (a number formatted by the caller); line() gives the record with its
// line end and starts the next.
class CsvRecord {
public:
    CsvRecord& add(std::string_view text);
    CsvRecord& add_raw(std::string_view number);
    std::string line();
    bool empty() const { return fields_ == 0; }

private:
    std::string text_;
    int fields_ = 0;
};

// Splits one record of `text` starting at `pos` (which it moves past the record and its line end,
// LF or CRLF): quoted fields may hold commas, doubled quotes and line ends. `fields` receives the
// unquoted fields. Returns false at the end of the text. An unterminated quote or text after a
// closing quote other than a comma or the line end sets `error` (a message without the file).
bool csv_next_record(std::string_view text, std::size_t& pos, std::vector<std::string>& fields,
                     std::string& error);

}  // namespace rheo
