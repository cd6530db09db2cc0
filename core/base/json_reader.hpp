#pragma once
// Reads a JSON document with errors that name the source and the JSON pointer of the bad value,
// and warnings for keys nobody asked for.
#include <istream>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/error.hpp"

namespace waymark::base {

// Deepest nesting of arrays and objects a document may have: far beyond any Waymark file, and far
// below what recursive copies of a nlohmann::json survive on a default stack.
inline constexpr int max_json_depth = 256;
inline constexpr double max_coordinate = 1e6;  // m: 1,000 km, beyond any site

// Throws waymark::Error "<source>: nested deeper than 256 levels at byte N" before the text is parsed,
// when its arrays and objects nest deeper than `limit` (strings and their escapes are skipped).
void check_json_depth(std::string_view text, const std::string& source, int limit = max_json_depth);

// check_json_depth, then the parse; every failure is a waymark::Error naming the source ("<source>: not
// valid JSON (byte N): ...").
nlohmann::json parse_json(const std::string& text, const std::string& source);
// The same for a whole stream (a file opened by the caller).
nlohmann::json parse_json(std::istream& in, const std::string& source);

class JsonReader {
 public:
  JsonReader(const nlohmann::json& j, std::string source, std::string pointer, std::vector<std::string>* warnings)
      : j_(j), source_(std::move(source)), pointer_(std::move(pointer)), warnings_(warnings) {}
  ~JsonReader() noexcept(false);

  [[noreturn]] void fail(const std::string& what) const { throw Error(source_ + ": " + where() + ": " + what); }
  std::string where() const { return pointer_.empty() ? "/" : pointer_; }
  const nlohmann::json& value() const { return j_; }
  bool has(const std::string& key) const { return j_.is_object() && j_.contains(key); }

  JsonReader at(const std::string& key);  // a required member
  JsonReader at(size_t index) const;      // an array element
  size_t size() const;                    // of an array; fails if not an array
  void expect_object() const;

  double number() const;
  double finite_number() const;
  // A length or coordinate in metres: finite and within +-max_coordinate, so that every sink (DXF, PDF,
  // NAV350 millimetres, glTF) can write it.
  double coordinate() const;
  double positive() const;
  double nonnegative() const;
  double probability() const;  // in (0, 1)
  // A physical quantity in its stated range [lo, hi] (`unit` for the message, e.g. "m"), so that nothing
  // computed from it overflows to inf or NaN.
  double within(double lo, double hi, const std::string& unit) const;
  double within(const std::string& key, double fallback, double lo, double hi, const std::string& unit);
  int integer() const;
  bool boolean() const;
  std::string string() const;

  double number(const std::string& key, double fallback);
  double positive(const std::string& key, double fallback);
  double nonnegative(const std::string& key, double fallback);
  bool boolean(const std::string& key, bool fallback);
  std::string string(const std::string& key, const std::string& fallback);
  // Marks a key as known without reading it (a section a feature owns).
  void accept(const std::string& key) { used_.insert(key); }
  // A key that is known but no longer used: a warning naming its place, and it is not kept on save.
  void retire(const std::string& key, const std::string& why);
  // The members of an object nobody has read so far, verbatim (kept so that a save loses nothing).
  nlohmann::json unread() const;

 private:
  static std::string escape(const std::string& key);
  const nlohmann::json& j_;
  std::string source_, pointer_;
  std::vector<std::string>* warnings_;
  std::set<std::string> used_;
  mutable bool kept_ = false;  // unread() was asked: the unknown keys are kept, not dropped
};

}  // namespace waymark::base
