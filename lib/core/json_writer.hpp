// JsonWriter: builds a JSON document as text, in the order the caller writes it, with a fixed
// number format so that the same figures always give the same bytes (reports are regressed
// against golden files). Doubles use the shortest representation that round-trips; NaN and
// infinities, which JSON lacks, are written as null.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace tetfront {

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view name);  // inside an object, before each value
  JsonWriter& value(double number);
  JsonWriter& value(std::int64_t number);
  JsonWriter& value(std::uint64_t number);
  JsonWriter& value(int number) { return value(static_cast<std::int64_t>(number)); }
  JsonWriter& value(bool flag);
  JsonWriter& value(std::string_view text);
  JsonWriter& value(const char* text) { return value(std::string_view(text)); }
  JsonWriter& null();

  // Shorthand for key(name).value(v).
  template <typename T>
  JsonWriter& field(std::string_view name, const T& v) {
    key(name);
    return value(v);
  }

  // The document, indented by two spaces, ending in a newline.
  std::string str() const { return text_ + "\n"; }

 private:
  void before_value();
  void newline();
  void close(char bracket);

  std::string text_;
  std::vector<bool> has_items_;  // per open container: whether it has an item yet
  bool after_key_ = false;
};

std::string json_escape(std::string_view text);

}  // namespace tetfront
