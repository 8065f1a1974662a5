#include "sistr/recording/json_fields.hpp"

#include <fstream>

namespace sistr::recording {

nlohmann::json ReadJsonFile(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw Error(file.string() + ": cannot open");
    try {
        return nlohmann::json::parse(in);
    } catch (const nlohmann::json::parse_error& e) {
        throw Error(file.string() + ": not JSON: " + e.what());
    }
}

void WriteJsonFile(const std::filesystem::path& file, const nlohmann::json& json) {
    std::ofstream out(file);
    out << json.dump(2) << '\n';
    if (!out.flush()) throw Error(file.string() + ": cannot write");
}

const nlohmann::json& JsonFields::At(const std::string& pointer) const {
    const nlohmann::json::json_pointer p(pointer);
    if (!root_.contains(p)) throw Error(Where(pointer) + " is missing");
    return root_.at(p);
}

std::size_t JsonFields::ArraySize(const std::string& pointer) const {
    const nlohmann::json& v = At(pointer);
    if (!v.is_array()) throw Error(Where(pointer) + " is " + v.dump() + ", expected a list");
    return v.size();
}

}  // namespace sistr::recording
