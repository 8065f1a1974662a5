#pragma once
// Reading a user's YAML script strictly, once, at the edge: every error names the file, the
// line, the key path and the expected form; keys the schema does not know are errors.
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>

#include "sistr/core/pose.hpp"

namespace sistr::config {

class YamlFields {
  public:
    explicit YamlFields(std::filesystem::path file) : file_(std::move(file)) {}

    // Parses the file; syntax errors name the line and column.
    YAML::Node Load() const;
    // Parses `text` as if it were the file's contents (a file compiled into the program).
    YAML::Node LoadText(const std::string& text) const;

    [[noreturn]] void Fail(const YAML::Node& node, const std::string& key_path,
                           const std::string& what) const;

    // The node must be a map whose keys are all in `allowed`.
    void ExpectMap(const YAML::Node& node, const std::string& key_path,
                   std::initializer_list<std::string_view> allowed) const;
    void ExpectSequence(const YAML::Node& node, const std::string& key_path) const;

    // Children of a map, by key; a missing required key is an error at the map's line.
    YAML::Node Required(const YAML::Node& map, const std::string& key_path,
                        const std::string& key) const;

    // The key node of `key` in `map` (its line is where the user wrote the key).
    YAML::Node KeyOf(const YAML::Node& map, const std::string& key) const;

    double Number(const YAML::Node& node, const std::string& key_path) const;
    double NumberOr(const YAML::Node& map, const std::string& key_path, const std::string& key,
                    double fallback) const;
    double PositiveNumber(const YAML::Node& node, const std::string& key_path) const;
    long long Integer(const YAML::Node& node, const std::string& key_path) const;
    bool Boolean(const YAML::Node& node, const std::string& key_path) const;
    std::string String(const YAML::Node& node, const std::string& key_path) const;
    // One of `choices`, returned as given.
    std::string Choice(const YAML::Node& node, const std::string& key_path,
                       std::initializer_list<std::string_view> choices) const;
    Eigen::Vector3d Vector3(const YAML::Node& node, const std::string& key_path) const;
    // {xyz: [x, y, z], rpy: [r, p, y]} in radians or {xyz: .., rpy_deg: [..]} in degrees;
    // missing rotation = level. `extra_keys` may also appear in the map (read by the caller).
    Pose PoseOf(const YAML::Node& node, const std::string& key_path,
                std::initializer_list<std::string_view> extra_keys = {}) const;

    const std::filesystem::path& File() const { return file_; }

  private:
    std::filesystem::path file_;
};

}  // namespace sistr::config
