#include "cli/output_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace mpm::cli {

void requireWritable(const std::string& path) {
  namespace fs = std::filesystem;
  auto fail = [&](const std::string& why) {
    throw std::runtime_error("cannot write '" + path + "': " + why);
  };
  if (path.empty()) fail("empty file name");
  std::error_code ec;
  if (fs::is_directory(path, ec)) fail(std::strerror(EISDIR));
  fs::path folder = fs::path(path).parent_path();
  if (folder.empty()) folder = ".";
  // Every prefix must be a folder: "/etc/hostname/x" fails at the regular file.
  if (!fs::exists(folder, ec)) fail(std::strerror(ENOENT));
  if (!fs::is_directory(folder, ec)) fail(std::strerror(ENOTDIR));
  if (::access(folder.c_str(), W_OK) != 0) fail(std::strerror(errno));
}

void writeFileAtomically(const std::string& path, const std::string& content) {
  const std::string tmp = path + ".tmp" + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) {
    throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  }
  const bool written = std::fwrite(content.data(), 1, content.size(), f) == content.size();
  const bool closed = std::fclose(f) == 0;
  if (!written || !closed || std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write '" + path + "': " + why);
  }
}

}  // namespace mpm::cli
