#pragma once
/// Minimal levelled logging to stderr. Level from WDT_LOG (error|warn|info|debug), default info.
#include <string_view>

namespace wdt {

enum class LogLevel { kError = 0, kWarn = 1, kInfo = 2, kDebug = 3 };

/// Current threshold (read once from WDT_LOG).
LogLevel log_level();
void set_log_level(LogLevel level);
/// Writes "[wdt level] message" to stderr if level passes the threshold. Thread-safe.
void log(LogLevel level, std::string_view message);
inline void log_info(std::string_view m) { log(LogLevel::kInfo, m); }
inline void log_warn(std::string_view m) { log(LogLevel::kWarn, m); }
inline void log_debug(std::string_view m) { log(LogLevel::kDebug, m); }

}  // namespace wdt
