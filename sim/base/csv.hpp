// CSV as RFC 4180 has it, for every CSV file swarmbox writes or reads (trajectory.csv,
// results.csv, sweep_summary.csv): fields quoted when they hold a comma, quote, CR or LF (quotes
// doubled), records ended by LF or CRLF, quoted fields free to span lines.
#pragma once

#include <cstddef>
#include <istream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace swarmbox {

/// One CSV field, quoted when it holds a comma, quote, CR or LF.
std::string csv_field(std::string_view text);

/// Joins fields into one CSV record, without the line end.
std::string csv_record(const std::vector<std::string>& fields);

/// Reads records one at a time. A record without quotes is split in place (no copy per field),
/// so reading a file of millions of lines stays fast.
class CsvReader {
 public:
  enum class Status {
    record,  ///< a whole record, ended by a line end
    torn,    ///< the last record of the input, cut off: no line end, or a quote never closed
    end,     ///< no more input
  };

  explicit CsvReader(std::istream& in) : in_(in) {}

  /// Reads the next record. A blank line is a record of one empty field.
  Status next();
  /// The fields of the record just read (also of a torn one); valid until the next call.
  const std::vector<std::string_view>& fields() const { return fields_; }
  /// The line the record just read starts on, 1-based.
  std::size_t line() const { return line_; }

 private:
  std::istream& in_;
  std::string text_;      ///< the record as read, line ends between its lines
  std::string unquoted_;  ///< the fields of a quoted record, back to back
  std::vector<std::string_view> fields_;
  std::size_t line_ = 0;       ///< first line of the current record
  std::size_t next_line_ = 1;  ///< first line of the next record
};

/// The next whole record as strings, or nothing at the end of the input and for a torn last
/// record (a record cut off while being written is not a record).
std::optional<std::vector<std::string>> read_csv_record(std::istream& in);

}  // namespace swarmbox
