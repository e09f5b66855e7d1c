#pragma once
/// Parsing of the benchmark's --maps argument.
#include <string>
#include <vector>

namespace wdt {

/// The paper's split: A..O train, P..U test.
std::vector<std::string> train_maps();
std::vector<std::string> test_maps();

/// Parses "P..U", "A,C,F", "train", "test", "all", or mixes joined by commas ("A..C,T").
/// Single upper-case letters A..U are the shipped maps; other names (user maps) pass through
/// unchanged, as do paths ending in .yaml. Duplicates are dropped, order kept. Throws Error with a
/// one-line message on a malformed range ("P..", "U..P", "a..c") or an empty list.
/// Entries are split on commas outside double quotes, and spaces around them dropped; a quoted
/// entry ("my maps/a,b.yaml") is taken literally, as a path.
std::vector<std::string> parse_map_list(const std::string& spec);

/// Every --maps argument of a command line (the option may be repeated), merged in order, with
/// duplicates dropped. An argument that names an existing .yaml file is one path, never split, so
/// paths with spaces or commas work unquoted too; the others are parsed as by parse_map_list.
std::vector<std::string> parse_map_args(const std::vector<std::string>& args);

/// Parses "1..10", "1,4,7" or "all" into 1-based target ids (1..10). Throws Error when malformed.
std::vector<int> parse_target_list(const std::string& spec);

}  // namespace wdt
