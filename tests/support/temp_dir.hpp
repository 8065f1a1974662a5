#pragma once
// A fresh directory under the system's temporary directory, removed with its contents when the
// test ends.
#include <filesystem>
#include <string>

namespace sistr::testing {

class TempDir {
  public:
    explicit TempDir(const std::string& name);
    ~TempDir();
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& Path() const { return path_; }
    std::filesystem::path operator/(const std::string& child) const { return path_ / child; }
    // Writes `content` to a file in the directory and returns its path.
    std::filesystem::path Write(const std::string& file, const std::string& content) const;

  private:
    std::filesystem::path path_;
};

}  // namespace sistr::testing
