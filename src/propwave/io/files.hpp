#pragma once
// Writing files so that a reader never sees half of one: write a temporary file beside the
// target, flush it, then rename it over the target (atomic on POSIX file systems).
#include <filesystem>
#include <string>

namespace propwave::io {

void write_file_atomic(const std::filesystem::path& path, const std::string& content);
std::string read_text_file(const std::filesystem::path& path);  // InputError when unreadable
// 64-bit FNV-1a hash as 16 hex digits: a stable fingerprint of resolved inputs.
std::string fingerprint(const std::string& text);

}  // namespace propwave::io
