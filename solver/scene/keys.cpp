#include "scene/keys.hpp"

#include "core/error.hpp"

#include <cmath>
#include <sstream>

namespace sph {

Keys::Keys(const toml::table& table, std::string file, std::string path)
    : table_(&table), file_(std::move(file)), path_(std::move(path)) {}

static std::string location(const std::string& file, const toml::source_region& r) {
  std::ostringstream o;
  o << file;
  if (r.begin.line) o << ':' << r.begin.line << ':' << r.begin.column;
  return o.str();
}

std::string Keys::where(std::string_view key) const {
  const toml::node* n = table_->get(key);
  const std::string full = path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  return location(file_, n ? n->source() : table_->source()) + ": key '" + full + "'";
}

std::string Keys::where() const {
  return location(file_, table_->source()) + ": table '" + (path_.empty() ? "<top level>" : path_) + "'";
}

bool Keys::has(std::string_view key) const { return table_->contains(key); }

void Keys::fail(std::string_view key, const std::string& message) const {
  throw InputError(where(key) + ": " + message);
}

const toml::node& Keys::require(std::string_view key) const {
  read_.insert(std::string(key));
  const toml::node* n = table_->get(key);
  if (!n) {
    // A typo shows up as a missing key: name the keys present that nobody has asked for yet.
    std::string unread;
    for (const auto& [k, v] : *table_)
      if (!read_.count(std::string(k.str()))) unread += (unread.empty() ? "" : ", ") + std::string(k.str());
    throw InputError(where() + ": missing required key '" + std::string(key) + "'" +
                     (unread.empty() ? "" : " (present here but not recognised: " + unread + ")"));
  }
  return *n;
}

static std::string show(const toml::node& n) {
  std::ostringstream o;
  n.visit([&](const auto& v) {
    if constexpr (toml::is_string<decltype(v)>) o << '"' << v.get() << '"';
    else o << v;
  });
  return o.str();
}

double Keys::number(std::string_view key, std::string_view unit, Range range) {
  const toml::node& n = require(key);
  const auto v = n.value<double>();
  if (!v) fail(key, "value " + show(n) + " is not a number (expected " + std::string(unit) + ")");
  if (!range.contains(*v)) {
    std::ostringstream o;
    o << "value " << *v << ' ' << unit << " is not allowed: must be " << range.describe() << ' ' << unit;
    fail(key, o.str());
  }
  return *v;
}

double Keys::number(std::string_view key, std::string_view unit, Range range, double fallback) {
  if (!has(key)) {
    read_.insert(std::string(key));
    return fallback;
  }
  return number(key, unit, range);
}

int Keys::integer(std::string_view key, Range range, int fallback) {
  if (!has(key)) {
    read_.insert(std::string(key));
    return fallback;
  }
  const toml::node& n = require(key);
  const auto v = n.value<int64_t>();
  if (!v || !n.is_integer()) fail(key, "value " + show(n) + " is not an integer");
  if (!range.contains(static_cast<double>(*v)))
    fail(key, "value " + std::to_string(*v) + " is not allowed: must be " + range.describe());
  return static_cast<int>(*v);
}

bool Keys::boolean(std::string_view key, bool fallback) {
  if (!has(key)) {
    read_.insert(std::string(key));
    return fallback;
  }
  const toml::node& n = require(key);
  if (!n.is_boolean()) fail(key, "value " + show(n) + " is not true or false");
  return *n.value<bool>();
}

std::string Keys::text(std::string_view key) {
  const toml::node& n = require(key);
  if (!n.is_string()) fail(key, "value " + show(n) + " is not a string");
  return *n.value<std::string>();
}

static std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + ("\"" + x + "\"");
  return s;
}

std::string Keys::text(std::string_view key, const std::vector<std::string>& allowed) {
  const std::string s = text(key);
  for (const auto& a : allowed)
    if (a == s) return s;
  fail(key, "value \"" + s + "\" is not allowed: must be one of " + join(allowed));
}

std::string Keys::text(std::string_view key, const std::vector<std::string>& allowed, std::string fallback) {
  if (!has(key)) {
    read_.insert(std::string(key));
    return fallback;
  }
  return text(key, allowed);
}

std::vector<std::string> Keys::texts(std::string_view key) {
  const toml::node& n = require(key);
  const toml::array* a = n.as_array();
  if (!a) fail(key, "value " + show(n) + " is not an array of strings");
  std::vector<std::string> out;
  for (const auto& e : *a) {
    if (!e.is_string()) fail(key, "element " + show(e) + " is not a string");
    out.push_back(*e.value<std::string>());
  }
  return out;
}

static std::optional<Vec2> as_vec2(const toml::node& n) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 2) return std::nullopt;
  const auto x = (*a)[0].value<double>(), y = (*a)[1].value<double>();
  if (!x || !y || !std::isfinite(*x) || !std::isfinite(*y)) return std::nullopt;
  return Vec2(*x, *y);
}

Vec2 Keys::vec2(std::string_view key, std::string_view unit) {
  const toml::node& n = require(key);
  const auto v = as_vec2(n);
  if (!v) fail(key, "value " + show(n) + " is not a pair of finite numbers [x, y] in " + std::string(unit));
  return *v;
}

Vec2 Keys::vec2(std::string_view key, std::string_view unit, Vec2 fallback) {
  if (!has(key)) {
    read_.insert(std::string(key));
    return fallback;
  }
  return vec2(key, unit);
}

std::vector<Vec2> Keys::points(std::string_view key, std::string_view unit) {
  const toml::node& n = require(key);
  const toml::array* a = n.as_array();
  if (!a) fail(key, "value " + show(n) + " is not an array of [x, y] points in " + std::string(unit));
  std::vector<Vec2> out;
  for (const auto& e : *a) {
    const auto v = as_vec2(e);
    if (!v) fail(key, "element " + show(e) + " is not a pair of finite numbers [x, y] in " + std::string(unit));
    out.push_back(*v);
  }
  return out;
}

std::optional<Keys> Keys::table(std::string_view key) {
  read_.insert(std::string(key));
  const toml::node* n = table_->get(key);
  if (!n) return std::nullopt;
  if (!n->is_table()) fail(key, "must be a table [" + std::string(key) + "]");
  return Keys(*n->as_table(), file_, path_.empty() ? std::string(key) : path_ + "." + std::string(key));
}

std::vector<Keys> Keys::tables(std::string_view key) {
  read_.insert(std::string(key));
  std::vector<Keys> out;
  const toml::node* n = table_->get(key);
  if (!n) return out;
  const toml::array* a = n->as_array();
  if (!a || !a->is_array_of_tables()) fail(key, "must be an array of tables [[" + std::string(key) + "]]");
  const std::string base = path_.empty() ? std::string(key) : path_ + "." + std::string(key);
  for (std::size_t i = 0; i < a->size(); ++i)
    out.emplace_back(*(*a)[i].as_table(), file_, base + "[" + std::to_string(i) + "]");
  return out;
}

void Keys::finish() const {
  for (const auto& [k, v] : *table_) {
    const std::string key(k.str());
    if (read_.count(key)) continue;
    std::string allowed;
    for (const auto& r : read_) allowed += (allowed.empty() ? "" : ", ") + r;
    throw InputError(location(file_, v.source()) + ": unknown key '" + (path_.empty() ? key : path_ + "." + key) +
                     "'; allowed here: " + (allowed.empty() ? "none" : allowed));
  }
}

}  // namespace sph
