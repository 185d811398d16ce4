#include "sim/base/csv.hpp"

#include <algorithm>

namespace swarmbox {

std::string csv_field(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string csv_record(const std::vector<std::string>& fields) {
  std::string line;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) line += ',';
    line += csv_field(fields[i]);
  }
  return line;
}

CsvReader::Status CsvReader::next() {
  fields_.clear();
  line_ = next_line_;
  if (!std::getline(in_, text_)) return Status::end;
  ++next_line_;
  bool ended = !in_.eof();  // getline stopped at a line end, not at the end of the input
  // A quoted field may hold line ends: an odd number of quotes so far means one is still open.
  std::size_t quotes = static_cast<std::size_t>(std::count(text_.begin(), text_.end(), '"'));
  std::string more;
  while (quotes % 2 == 1 && ended && std::getline(in_, more)) {
    ++next_line_;
    ended = !in_.eof();
    quotes += static_cast<std::size_t>(std::count(more.begin(), more.end(), '"'));
    text_ += '\n';
    text_ += more;
  }
  const bool torn = !ended || quotes % 2 == 1;
  if (!torn && !text_.empty() && text_.back() == '\r') text_.pop_back();  // CRLF

  const std::string_view text(text_);
  if (quotes == 0) {
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = text.find(',', start);
      fields_.push_back(
          text.substr(start, comma == std::string_view::npos ? comma : comma - start));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
  } else {
    // Fields back to back in unquoted_, their ends in `ends`, the views made once it is built.
    unquoted_.clear();
    std::vector<std::size_t> ends;
    bool quoted = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
      const char c = text[i];
      if (c == '"') {
        if (quoted && i + 1 < text.size() && text[i + 1] == '"') {
          unquoted_ += '"';
          ++i;
        } else {
          quoted = !quoted;
        }
      } else if (c == ',' && !quoted) {
        ends.push_back(unquoted_.size());
      } else {
        unquoted_ += c;
      }
    }
    ends.push_back(unquoted_.size());
    std::size_t start = 0;
    for (std::size_t end : ends) {
      fields_.emplace_back(unquoted_.data() + start, end - start);
      start = end;
    }
  }
  return torn ? Status::torn : Status::record;
}

std::optional<std::vector<std::string>> read_csv_record(std::istream& in) {
  CsvReader reader(in);  // reads no further than the record's line end: no state is lost
  if (reader.next() != CsvReader::Status::record) return std::nullopt;
  return std::vector<std::string>(reader.fields().begin(), reader.fields().end());
}

}  // namespace swarmbox
