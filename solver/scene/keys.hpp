#pragma once
// Reads one TOML table of a scene with checking: every key is looked up through a Keys object, which
// knows the file, the table's path and each node's line, so every error names file:line, the key,
// the value, its unit and what is allowed. finish() rejects keys nobody asked for (typos).
#include "core/particles.hpp"
#include "scene/range.hpp"

#include <toml++/toml.h>

#include <limits>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace sph {

class Keys {
 public:
  Keys(const toml::table& table, std::string file, std::string path);

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  std::string where(std::string_view key) const;  // "file:line:col: key 'path.key'"
  std::string where() const;                     // the table itself
  bool has(std::string_view key) const;

  double number(std::string_view key, std::string_view unit, Range range);
  double number(std::string_view key, std::string_view unit, Range range, double fallback);
  int integer(std::string_view key, Range range, int fallback);
  bool boolean(std::string_view key, bool fallback);
  std::string text(std::string_view key, const std::vector<std::string>& allowed);
  std::string text(std::string_view key, const std::vector<std::string>& allowed, std::string fallback);
  std::string text(std::string_view key);  // any string
  Vec2 vec2(std::string_view key, std::string_view unit);
  Vec2 vec2(std::string_view key, std::string_view unit, Vec2 fallback);
  std::vector<Vec2> points(std::string_view key, std::string_view unit);  // [[x, y], ...]
  std::vector<std::string> texts(std::string_view key);
  // Sub-tables: a [section] or an array of [[sections]].
  std::optional<Keys> table(std::string_view key);
  std::vector<Keys> tables(std::string_view key);

  // Throws for every key present but never read, listing the allowed ones.
  void finish() const;
  // Marks keys read by someone else (a section consumed by an effect) as known.
  void accept(std::string_view key) { read_.insert(std::string(key)); }

  [[noreturn]] void fail(std::string_view key, const std::string& message) const;

 private:
  const toml::node& require(std::string_view key) const;
  const toml::table* table_;
  std::string file_, path_;
  mutable std::set<std::string> read_;
};

}  // namespace sph
