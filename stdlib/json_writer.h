#pragma once
// A small streaming JSON writer: keys in the order written, numbers in shortest round-trip form
// (fmt), never NaN or infinity (written as null), two-space indentation, a final newline.
// Deterministic: the same calls give the same bytes.

#include <string>
#include <string_view>
#include <vector>

namespace fishbone::stdlib {

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  // The key of the next value inside an object.
  JsonWriter& key(std::string_view name);
  JsonWriter& value(double number);
  JsonWriter& value(long long number);
  JsonWriter& value(unsigned long long number);
  JsonWriter& value(int number) { return value(static_cast<long long>(number)); }
  JsonWriter& value(std::size_t number) { return value(static_cast<unsigned long long>(number)); }
  JsonWriter& value(bool flag);
  JsonWriter& value(std::string_view text);
  JsonWriter& value(const char* text) { return value(std::string_view(text)); }
  JsonWriter& null();

  // The document; precondition: every object and array is closed.
  std::string str() const;

 private:
  void before_value();
  JsonWriter& close(char bracket);
  void newline();

  std::string out_;
  struct Level {
    bool array;
    bool empty;
  };
  std::vector<Level> levels_;
  bool after_key_ = false;
};

// `text` as a JSON string literal, quotes included.
std::string json_quote(std::string_view text);

}  // namespace fishbone::stdlib
