#include "wdt/eval/map_list.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <filesystem>
#include <system_error>

#include "wdt/core/error.hpp"

namespace wdt {

std::vector<std::string> train_maps() {
  std::vector<std::string> v;
  for (char c = 'A'; c <= 'O'; ++c) v.emplace_back(1, c);
  return v;
}
std::vector<std::string> test_maps() {
  std::vector<std::string> v;
  for (char c = 'P'; c <= 'U'; ++c) v.emplace_back(1, c);
  return v;
}

namespace {
std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else if (!std::isspace(static_cast<unsigned char>(c))) {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}
bool is_shipped(const std::string& s) { return s.size() == 1 && s[0] >= 'A' && s[0] <= 'U'; }
}  // namespace

namespace {
std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

// One --maps entry: a name, a short form, or a path. quoted: taken literally (a path).
struct MapEntry {
  std::string text;
  bool quoted = false;
};

// Splits on commas outside double quotes; spaces around entries are dropped, spaces inside kept.
std::vector<MapEntry> split_map_entries(const std::string& spec) {
  std::vector<MapEntry> out;
  MapEntry cur;
  bool in_quotes = false, was_quoted = false;
  std::string raw;
  const auto flush = [&] {
    cur.text = was_quoted ? raw : trim(raw);
    cur.quoted = was_quoted;
    out.push_back(cur);
    raw.clear();
    was_quoted = false;
  };
  for (char c : spec) {
    if (c == '"') {
      if (!in_quotes && !trim(raw).empty())
        throw Error("", "--maps", "a quote must open an entry in '" + spec + "'");
      if (!in_quotes) raw.clear();
      in_quotes = !in_quotes;
      was_quoted = true;
    } else if (c == ',' && !in_quotes) {
      flush();
    } else if (!was_quoted || in_quotes) {
      raw += c;
    } else if (!std::isspace(static_cast<unsigned char>(c))) {
      throw Error("", "--maps", "text after a closing quote in '" + spec + "'");
    }
  }
  if (in_quotes) throw Error("", "--maps", "unclosed quote in '" + spec + "'");
  flush();
  return out;
}
}  // namespace

std::vector<std::string> parse_map_list(const std::string& spec) { return parse_map_args({spec}); }

std::vector<std::string> parse_map_args(const std::vector<std::string>& args) {
  std::vector<std::string> out;
  auto add = [&](const std::string& m) {
    if (std::find(out.begin(), out.end(), m) == out.end()) out.push_back(m);
  };
  for (const std::string& spec : args) {
    // A whole argument naming an existing .yaml file is one path, commas and spaces included.
    const std::string whole = trim(spec);
    std::error_code ec;
    if (whole.ends_with(".yaml") && std::filesystem::is_regular_file(whole, ec)) {
      add(whole);
      continue;
    }
    for (const MapEntry& e : split_map_entries(spec)) {
      const std::string& part = e.text;
      if (part.empty()) throw Error("", "--maps", "empty entry in '" + spec + "'");
      if (e.quoted) {
        add(part);
        continue;
      }
      if (part == "train" || part == "test" || part == "all") {
        if (part != "test")
          for (auto& m : train_maps()) add(m);
        if (part != "train")
          for (auto& m : test_maps()) add(m);
        continue;
      }
      const auto dots = part.find("..");
      if (dots != std::string::npos && !part.ends_with(".yaml") && part.find('/') == std::string::npos) {
        const std::string a = trim(part.substr(0, dots)), b = trim(part.substr(dots + 2));
        if (!is_shipped(a) || !is_shipped(b))
          throw Error("", "--maps", "bad range '" + part + "': use single map letters A..U, e.g. P..U");
        if (a[0] > b[0]) throw Error("", "--maps", "bad range '" + part + "': " + a + " comes after " + b);
        for (char c = a[0]; c <= b[0]; ++c) add(std::string(1, c));
        continue;
      }
      add(part);
    }
  }
  if (out.empty()) throw Error("", "--maps", "no maps given");
  return out;
}

std::vector<int> parse_target_list(const std::string& spec) {
  if (spec == "all") return {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  std::vector<int> out;
  auto num = [&](const std::string& s) {
    int v = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size() || v < 1 || v > 10)
      throw Error("", "--targets", "bad target '" + s + "' in '" + spec + "' (1..10)");
    return v;
  };
  for (const std::string& part : split(spec, ',')) {
    const auto dots = part.find("..");
    if (dots != std::string::npos) {
      const int a = num(part.substr(0, dots)), b = num(part.substr(dots + 2));
      if (a > b) throw Error("", "--targets", "bad range '" + part + "'");
      for (int i = a; i <= b; ++i)
        if (std::find(out.begin(), out.end(), i) == out.end()) out.push_back(i);
    } else {
      const int v = num(part);
      if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
    }
  }
  return out;
}

}  // namespace wdt
