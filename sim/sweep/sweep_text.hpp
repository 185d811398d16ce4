// Small text helpers shared by the sweep files: shortest round-trip numbers, JSON strings and
// RFC 4180 CSV fields and records.
#pragma once

#include <istream>
#include <optional>
#include <string>
#include <vector>

namespace swarmbox {

/// The shortest text that reads back as exactly `value` (std::to_chars), e.g. 0.25, 1e-07, 3.
std::string format_number(double value);

/// `text` as a JSON string literal, quotes included.
std::string json_string(const std::string& text);

/// One CSV field, quoted when it holds a comma, quote, CR or LF (quotes doubled).
std::string csv_field(const std::string& text);

/// Joins fields into one CSV record, without the line end.
std::string csv_record(const std::vector<std::string>& fields);

/// Reads the next CSV record (quoted fields may span lines). Returns nullopt at the end of the
/// input and for a torn last record: one not ended by a newline, or with an unclosed quote.
std::optional<std::vector<std::string>> read_csv_record(std::istream& in);

}  // namespace swarmbox
