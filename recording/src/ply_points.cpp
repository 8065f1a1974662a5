#include "sistr/recording/ply_points.hpp"

#include <bit>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "sistr/core/error.hpp"

namespace sistr::recording {
namespace {

enum class PlyFormat { kAscii, kBinaryLittle, kBinaryBig };

struct PlyProperty {
    std::string name;
    std::string type;             // scalar type, or the item type of a list
    std::string list_count_type;  // empty unless a list
};

struct PlyElement {
    std::string name;
    std::size_t count = 0;
    std::vector<PlyProperty> properties;
};

int TypeSize(const std::string& type) {
    if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
    if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
    if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" ||
        type == "float32")
        return 4;
    if (type == "double" || type == "float64") return 8;
    return 0;
}

double Decode(const unsigned char* bytes, const std::string& type, bool swap) {
    unsigned char b[8];
    const int n = TypeSize(type);
    for (int i = 0; i < n; ++i) b[i] = swap ? bytes[n - 1 - i] : bytes[i];
    auto as = [&b]<typename T>(T) {
        T v;
        std::memcpy(&v, b, sizeof v);
        return static_cast<double>(v);
    };
    if (type == "char" || type == "int8") return as(std::int8_t{});
    if (type == "uchar" || type == "uint8") return as(std::uint8_t{});
    if (type == "short" || type == "int16") return as(std::int16_t{});
    if (type == "ushort" || type == "uint16") return as(std::uint16_t{});
    if (type == "int" || type == "int32") return as(std::int32_t{});
    if (type == "uint" || type == "uint32") return as(std::uint32_t{});
    if (type == "float" || type == "float32") return as(float{});
    return as(double{});
}

[[noreturn]] void Fail(const std::filesystem::path& ply, const std::string& what) {
    throw Error(ply.string() + ": " + what);
}

}  // namespace

std::vector<Eigen::Vector3d> ReadPlyPoints(const std::filesystem::path& ply) {
    std::ifstream in(ply, std::ios::binary);
    if (!in) Fail(ply, "cannot open the PLY file");
    std::string line;
    int line_no = 0;
    auto next_line = [&]() {
        if (!std::getline(in, line))
            Fail(ply, "header ends before end_header (line " + std::to_string(line_no) + ")");
        ++line_no;
        if (!line.empty() && line.back() == '\r') line.pop_back();
    };
    next_line();
    if (line != "ply") Fail(ply, "line 1: expected \"ply\", got \"" + line + "\"");
    std::optional<PlyFormat> format;
    std::vector<PlyElement> elements;
    for (;;) {
        next_line();
        std::istringstream words(line);
        std::string keyword;
        words >> keyword;
        const std::string where = "line " + std::to_string(line_no) + ": ";
        if (keyword == "end_header") break;
        if (keyword == "comment" || keyword == "obj_info" || keyword.empty()) continue;
        if (keyword == "format") {
            std::string name, version;
            words >> name >> version;
            if (name == "ascii")
                format = PlyFormat::kAscii;
            else if (name == "binary_little_endian")
                format = PlyFormat::kBinaryLittle;
            else if (name == "binary_big_endian")
                format = PlyFormat::kBinaryBig;
            else
                Fail(ply, where + "format \"" + name +
                              "\": expected ascii, binary_little_endian or binary_big_endian");
        } else if (keyword == "element") {
            PlyElement e;
            long long count = -1;
            words >> e.name >> count;
            if (e.name.empty() || count < 0) Fail(ply, where + "expected \"element NAME COUNT\"");
            e.count = static_cast<std::size_t>(count);
            elements.push_back(e);
        } else if (keyword == "property") {
            if (elements.empty()) Fail(ply, where + "property before any element");
            PlyProperty p;
            std::string type;
            words >> type;
            if (type == "list")
                words >> p.list_count_type >> p.type >> p.name;
            else
                p.type = type, words >> p.name;
            if (TypeSize(p.type) == 0 ||
                (!p.list_count_type.empty() && TypeSize(p.list_count_type) == 0) ||
                p.name.empty()) {
                Fail(ply,
                     where + "property \"" + line + "\": expected a PLY scalar type and a name");
            }
            elements.back().properties.push_back(p);
        } else {
            Fail(ply, where + "unknown header keyword \"" + keyword + "\"");
        }
    }
    if (!format) Fail(ply, "the header has no format line");
    const bool swap =
        (*format == PlyFormat::kBinaryLittle) != (std::endian::native == std::endian::little);

    std::vector<Eigen::Vector3d> points;
    bool have_vertices = false;
    for (const PlyElement& e : elements) {
        const bool vertices = e.name == "vertex";
        int ix = -1, iy = -1, iz = -1;
        for (std::size_t k = 0; k < e.properties.size(); ++k) {
            const PlyProperty& p = e.properties[k];
            if (!vertices || !p.list_count_type.empty()) continue;
            if (p.name == "x") ix = static_cast<int>(k);
            if (p.name == "y") iy = static_cast<int>(k);
            if (p.name == "z") iz = static_cast<int>(k);
        }
        if (vertices) {
            if (ix < 0 || iy < 0 || iz < 0)
                Fail(ply, "element vertex has no scalar x, y and z properties");
            have_vertices = true;
            points.reserve(e.count);
        }
        std::vector<double> values(e.properties.size());
        for (std::size_t row = 0; row < e.count; ++row) {
            const std::string which = e.name + " " + std::to_string(row);
            if (*format == PlyFormat::kAscii) {
                next_line();
                std::istringstream words(line);
                for (std::size_t k = 0; k < e.properties.size(); ++k) {
                    const PlyProperty& p = e.properties[k];
                    // strtod, not >>: a map may hold "nan" or "inf", which the analysis then names.
                    std::string word;
                    char* end = nullptr;
                    const double v = (words >> word) ? std::strtod(word.c_str(), &end) : 0.0;
                    if (word.empty() || *end != '\0') {
                        Fail(ply, "line " + std::to_string(line_no) + " (" + which +
                                      "): expected a number for " + p.name +
                                      (word.empty() ? "" : ", got \"" + word + "\""));
                    }
                    if (!p.list_count_type.empty()) {
                        for (long long item = 0; item < static_cast<long long>(v); ++item) {
                            if (!(words >> word))
                                Fail(ply, "line " + std::to_string(line_no) + ": list " + p.name +
                                              " too short");
                        }
                    }
                    values[k] = v;
                }
            } else {
                unsigned char bytes[8];
                for (std::size_t k = 0; k < e.properties.size(); ++k) {
                    const PlyProperty& p = e.properties[k];
                    const std::string& type =
                        p.list_count_type.empty() ? p.type : p.list_count_type;
                    if (!in.read(reinterpret_cast<char*>(bytes), TypeSize(type))) {
                        Fail(ply, which + ": the file ends inside the element's data");
                    }
                    values[k] = Decode(bytes, type, swap);
                    if (!p.list_count_type.empty()) {
                        in.ignore(static_cast<std::streamsize>(values[k]) * TypeSize(p.type));
                    }
                }
            }
            if (vertices) points.emplace_back(values[ix], values[iy], values[iz]);
        }
        if (vertices) break;  // later elements (faces, ...) are not needed
    }
    if (!have_vertices) Fail(ply, "no vertex element");
    return points;
}

void WritePlyPoints(const std::filesystem::path& ply, const std::vector<Eigen::Vector3d>& points_w,
                    PlyEncoding encoding, std::string_view comment) {
    std::ofstream out(ply, std::ios::binary);
    if (!out) Fail(ply, "cannot write the PLY file");
    const char* type = encoding == PlyEncoding::kBinaryFloat ? "float" : "double";
    out << "ply\nformat " << (encoding == PlyEncoding::kAscii ? "ascii" : "binary_little_endian")
        << " 1.0\ncomment " << comment << "\nelement vertex " << points_w.size() << "\nproperty "
        << type << " x\nproperty " << type << " y\nproperty " << type << " z\nend_header\n";
    static_assert(std::endian::native == std::endian::little,
                  "the PLY writer assumes a little-endian host");
    if (encoding == PlyEncoding::kAscii) {
        // 17 significant digits read back to the same double.
        out.precision(17);
        for (const Eigen::Vector3d& p : points_w)
            out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    } else if (encoding == PlyEncoding::kBinaryDouble) {
        for (const Eigen::Vector3d& p : points_w)
            out.write(reinterpret_cast<const char*>(p.data()), 3 * sizeof(double));
    } else {
        std::vector<float> buffer;
        buffer.reserve(points_w.size() * 3);
        for (const Eigen::Vector3d& p : points_w) {
            buffer.push_back(static_cast<float>(p.x()));
            buffer.push_back(static_cast<float>(p.y()));
            buffer.push_back(static_cast<float>(p.z()));
        }
        out.write(reinterpret_cast<const char*>(buffer.data()),
                  static_cast<std::streamsize>(buffer.size() * sizeof(float)));
    }
    if (!out.flush()) Fail(ply, "writing failed");
}

}  // namespace sistr::recording
