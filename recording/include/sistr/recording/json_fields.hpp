#pragma once
// sistr's result files as JSON (map.json, landing_zone.json, a diagnosis): written the one way
// (2-space indent, keys sorted, every number in its shortest exact form, a line end, the write
// checked) and read by JSON pointer ("/grid/cell_m"), each error naming the file and the field.
//
//   const JsonFields f(ReadJsonFile(file), file.string());
//   const double cell = f.Get<double>("/grid/cell_m");  // "FILE: /grid/cell_m is missing"
#include <algorithm>
#include <cstddef>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <type_traits>
#include <vector>

#include "sistr/core/error.hpp"

namespace sistr::recording {

// Throws sistr::Error naming the file when it cannot be opened or is not JSON.
nlohmann::json ReadJsonFile(const std::filesystem::path& file);
// nlohmann::json's objects are ordered maps, so the bytes depend on the values only. Throws
// sistr::Error naming the file when it cannot be written.
void WriteJsonFile(const std::filesystem::path& file, const nlohmann::json& json);

class JsonFields {
  public:
    // `root` must outlive the reader.
    JsonFields(const nlohmann::json& root, std::string file)
        : root_(root), file_(std::move(file)) {}

    template <typename T>
    T Get(const std::string& pointer) const {
        const nlohmann::json& v = At(pointer);
        // nlohmann::json writes a NaN as null (JSON has no NaN): a slope of no returns, say.
        if constexpr (std::is_same_v<T, double>) {
            if (v.is_null()) return std::numeric_limits<double>::quiet_NaN();
        }
        if (!Holds<T>(v))
            throw Error(Where(pointer) + " is " + v.dump() + ", expected " + Expected<T>());
        return v.get<T>();
    }
    bool Has(const std::string& pointer) const {
        return root_.contains(nlohmann::json::json_pointer(pointer));
    }
    // The value itself; an Error naming it when it is missing.
    const nlohmann::json& At(const std::string& pointer) const;
    // The number of elements of the array at `pointer`; an Error when it is not an array.
    std::size_t ArraySize(const std::string& pointer) const;
    // "FILE: /pointer", the start of an error about that field.
    std::string Where(const std::string& pointer) const { return file_ + ": " + pointer; }

  private:
    template <typename T>
    static bool Holds(const nlohmann::json& v) {
        if constexpr (std::is_same_v<T, bool>)
            return v.is_boolean();
        else if constexpr (std::is_same_v<T, std::string>)
            return v.is_string();
        else if constexpr (std::is_same_v<T, std::vector<std::string>>)
            return v.is_array() &&
                   std::all_of(v.begin(), v.end(), [](const auto& e) { return e.is_string(); });
        else if constexpr (std::is_same_v<T, std::vector<double>>)
            return v.is_array() &&
                   std::all_of(v.begin(), v.end(), [](const auto& e) { return e.is_number(); });
        else if constexpr (std::is_integral_v<T> && std::is_unsigned_v<T>)
            return v.is_number_unsigned() ||
                   (v.is_number_integer() && v.template get<long long>() >= 0);
        else if constexpr (std::is_integral_v<T>)
            return v.is_number_integer();
        else
            return v.is_number();
    }
    template <typename T>
    static const char* Expected() {
        if constexpr (std::is_same_v<T, bool>)
            return "true or false";
        else if constexpr (std::is_same_v<T, std::string>)
            return "a string";
        else if constexpr (std::is_same_v<T, std::vector<std::string>>)
            return "a list of strings";
        else if constexpr (std::is_same_v<T, std::vector<double>>)
            return "a list of numbers";
        else if constexpr (std::is_integral_v<T> && std::is_unsigned_v<T>)
            return "a whole number >= 0";
        else if constexpr (std::is_integral_v<T>)
            return "a whole number";
        else
            return "a number";
    }
    const nlohmann::json& root_;
    std::string file_;
};

}  // namespace sistr::recording
