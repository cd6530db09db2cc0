#include "core/base/json_reader.hpp"

#include "core/base/format.hpp"

#include <sstream>

#include <climits>
#include <cmath>
#include <cstdint>
#include <exception>

namespace waymark::base {

void check_json_depth(std::string_view text, const std::string& source, int limit) {
  int depth = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;  // the escaped character, whatever it is
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limit)
        throw Error(source + ": nested deeper than " + std::to_string(limit) + " levels at byte " + std::to_string(i) +
                    ": not a Waymark file");
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

JsonReader::~JsonReader() noexcept(false) {
  if (!warnings_ || !j_.is_object() || std::uncaught_exceptions() > 0) return;
  for (const auto& item : j_.items())
    if (!used_.count(item.key()))
      warnings_->push_back(source_ + ": " + pointer_ + "/" + escape(item.key()) +
                           (kept_ ? ": unknown key, not used (kept when saved)" : ": unknown key, ignored"));
}

void JsonReader::retire(const std::string& key, const std::string& why) {
  if (!has(key)) return;
  used_.insert(key);
  if (warnings_) warnings_->push_back(source_ + ": " + pointer_ + "/" + escape(key) + ": " + why);
}

nlohmann::json JsonReader::unread() const {
  kept_ = true;
  nlohmann::json out = nlohmann::json::object();
  if (j_.is_object())
    for (const auto& item : j_.items())
      if (!used_.count(item.key())) out[item.key()] = item.value();
  return out;
}

std::string JsonReader::escape(const std::string& key) {
  std::string out;
  for (char ch : key) {
    if (ch == '~')
      out += "~0";
    else if (ch == '/')
      out += "~1";
    else
      out += ch;
  }
  return out;
}

nlohmann::json parse_json(const std::string& text, const std::string& source) {
  check_json_depth(text, source);  // before parsing: the copies of a deep document recurse
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw Error(source + ": not valid JSON (byte " + std::to_string(e.byte) + "): " + e.what());
  } catch (const nlohmann::json::exception& e) {  // e.g. a number too large for a double (found by fuzzing)
    throw Error(source + ": not valid JSON: " + e.what());
  }
}

nlohmann::json parse_json(std::istream& in, const std::string& source) {
  std::ostringstream text;
  text << in.rdbuf();
  return parse_json(text.str(), source);
}

void JsonReader::expect_object() const {
  if (!j_.is_object()) fail("expected an object");
}

JsonReader JsonReader::at(const std::string& key) {
  expect_object();
  if (!j_.contains(key)) fail("missing required key \"" + key + "\"");
  used_.insert(key);
  return JsonReader(j_.at(key), source_, pointer_ + "/" + escape(key), warnings_);
}

JsonReader JsonReader::at(size_t index) const {
  return JsonReader(j_.at(index), source_, pointer_ + "/" + std::to_string(index), warnings_);
}

size_t JsonReader::size() const {
  if (!j_.is_array()) fail("expected an array");
  return j_.size();
}

double JsonReader::number() const {
  if (!j_.is_number()) fail("expected a number");
  return j_.get<double>();
}
double JsonReader::finite_number() const {
  const double v = number();
  if (!std::isfinite(v)) fail("expected a finite number");
  return v;
}
double JsonReader::coordinate() const {
  const double v = finite_number();
  if (!(std::abs(v) <= max_coordinate))
    fail("expected metres within +-1,000 km (1e6 m), got " + j_.dump() + " (wrong units?)");
  return v;
}
double JsonReader::positive() const {
  const double v = finite_number();
  if (!(v > 0.0)) fail("expected a positive number, got " + j_.dump());
  return v;
}
double JsonReader::nonnegative() const {
  const double v = finite_number();
  if (!(v >= 0.0)) fail("expected a number >= 0, got " + j_.dump());
  return v;
}
double JsonReader::within(double lo, double hi, const std::string& unit) const {
  const double v = finite_number();
  if (!(v >= lo && v <= hi))
    fail("expected a value in [" + format("%g", lo) + ", " + format("%g", hi) + "]" + (unit.empty() ? "" : " " + unit) +
         ", got " + j_.dump());
  return v;
}
double JsonReader::within(const std::string& key, double fallback, double lo, double hi, const std::string& unit) {
  return has(key) ? at(key).within(lo, hi, unit) : fallback;
}
double JsonReader::probability() const {
  const double v = finite_number();
  if (!(v > 0.0 && v < 1.0)) fail("expected a probability in (0, 1), got " + j_.dump());
  return v;
}
int JsonReader::integer() const {
  if (!j_.is_number_integer()) fail("expected an integer");
  // get<int>() would wrap 2^32 + 1 to 1: out of range is an error, not another number.
  const bool fits = j_.is_number_unsigned() ? j_.get<std::uint64_t>() <= static_cast<std::uint64_t>(INT_MAX)
                                            : j_.get<std::int64_t>() >= INT_MIN && j_.get<std::int64_t>() <= INT_MAX;
  if (!fits)
    fail("expected an integer in " + std::to_string(INT_MIN) + ".." + std::to_string(INT_MAX) + ", got " + j_.dump());
  return static_cast<int>(j_.get<std::int64_t>());
}
bool JsonReader::boolean() const {
  if (!j_.is_boolean()) fail("expected true or false");
  return j_.get<bool>();
}
std::string JsonReader::string() const {
  if (!j_.is_string()) fail("expected a string");
  return j_.get<std::string>();
}

double JsonReader::number(const std::string& key, double fallback) {
  return has(key) ? at(key).finite_number() : fallback;
}
double JsonReader::positive(const std::string& key, double fallback) {
  return has(key) ? at(key).positive() : fallback;
}
double JsonReader::nonnegative(const std::string& key, double fallback) {
  return has(key) ? at(key).nonnegative() : fallback;
}
bool JsonReader::boolean(const std::string& key, bool fallback) { return has(key) ? at(key).boolean() : fallback; }
std::string JsonReader::string(const std::string& key, const std::string& fallback) {
  return has(key) ? at(key).string() : fallback;
}

}  // namespace waymark::base
