// csv.cpp: see csv.h.
#include "core/csv.h"

namespace rheo {

std::string csv_field(std::string_view text) {
    if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
    std::string out = "\"";
    for (char ch : text) {
        if (ch == '"') out += '"';
        out += ch;
    }
    out += '"';
    return out;
}

std::string csv_row(const std::vector<std::string>& fields) {
    CsvRecord r;
    for (const auto& f : fields) r.add(f);
    return r.line();
}

std::string csv_row(std::initializer_list<std::string_view> fields) {
    CsvRecord r;
    for (const auto f : fields) r.add(f);
    return r.line();
}

CsvRecord& CsvRecord::add(std::string_view text) {
    if (fields_++) text_ += ',';
    text_ += csv_field(text);
    return *this;
}

CsvRecord& CsvRecord::add_raw(std::string_view number) {
    if (fields_++) text_ += ',';
    text_ += number;
    return *this;
}

std::string CsvRecord::line() {
    std::string out = std::move(text_);
    out += '\n';
    text_.clear();
    fields_ = 0;
    return out;
}

bool csv_next_record(std::string_view text, std::size_t& pos, std::vector<std::string>& fields,
                     std::string& error) {
    fields.clear();
    error.clear();
    if (pos >= text.size()) return false;
    std::string cur;
    const std::size_t n = text.size();
    while (true) {
        if (pos < n && text[pos] == '"') {  // a quoted field
            ++pos;
            while (true) {
                if (pos >= n) {
                    error = "a quoted field has no closing double quote";
                    fields.push_back(std::move(cur));
                    return true;
                }
                if (text[pos] == '"') {
                    if (pos + 1 < n && text[pos + 1] == '"') {
                        cur += '"';
                        pos += 2;
                        continue;
                    }
                    ++pos;
                    break;
                }
                cur += text[pos++];
            }
            if (pos < n && text[pos] == '\r' && pos + 1 < n && text[pos + 1] == '\n') ++pos;
            if (pos < n && text[pos] != ',' && text[pos] != '\n') {
                error = "text after the closing double quote of a field (a quote inside a field is "
                        "written twice, the field in quotes)";
                while (pos < n && text[pos] != '\n') ++pos;
                if (pos < n) ++pos;
                fields.push_back(std::move(cur));
                return true;
            }
        } else {
            while (pos < n && text[pos] != ',' && text[pos] != '\n') cur += text[pos++];
            if (!cur.empty() && cur.back() == '\r' && (pos >= n || text[pos] == '\n')) cur.pop_back();
        }
        fields.push_back(std::move(cur));
        cur.clear();
        if (pos >= n) return true;
        if (text[pos++] == '\n') return true;
        // a comma: the next field (a comma at the very end gives an empty last field)
        if (pos >= n) {
            fields.emplace_back();
            return true;
        }
    }
}

}  // namespace rheo
