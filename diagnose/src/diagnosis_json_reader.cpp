// A diagnosis file (spec section 6, "sistr-diagnosis/1") read back into the Diagnosis that
// DiagnosisJson wrote it from. Every key the writer writes is required except timing_s, which
// spec 6 does not have; a key the Diagnosis has no place for is refused rather than dropped
// (docs/diagnose.md), so a file that reads is written back as it was. Spec 6.1's `correlates`
// and `empirical` effect are read.
#include <algorithm>
#include <array>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "sistr/core/axis.hpp"
#include "sistr/core/error.hpp"
#include "sistr/diagnose/diagnosis.hpp"
#include "sistr/recording/json_fields.hpp"

namespace sistr::diagnose {
namespace {

using recording::JsonFields;
using Keys = std::vector<std::string_view>;

constexpr std::string_view kFormat = "sistr-diagnosis/1";

const Keys kTopKeys = {"format",  "mismatch",    "baseline", "regions",
                       "effects", "unexplained", "timing_s"};
const Keys kFitKeys = {"scans", "gantry"};
const Keys kChannelFitKeys = {"n", "rms_m", "nll_per_sample"};
const Keys kRegionKeys = {"channel", "t0", "t1", "beam0", "beam1", "axis", "what"};
const Keys kEffectKeys = {"name",      "params", "stderr",     "region",
                          "delta_bic", "after",  "explanation"};
const Keys kCorrelateKeys = {"variable", "explained_fraction"};

// The pointer of `key` inside the object at `pointer`, escaped ("/" and "~" in a key).
std::string Child(const std::string& pointer, const std::string& key) {
    return (nlohmann::json::json_pointer(pointer) / key).to_string();
}
std::string Element(const std::string& pointer, std::size_t i) {
    return pointer + "/" + std::to_string(i);
}

std::string Join(const Keys& names) {
    std::string joined;
    for (std::string_view name : names) joined += (joined.empty() ? "" : ", ") + std::string(name);
    return joined;
}

const nlohmann::json& ObjectAt(const JsonFields& f, const std::string& pointer) {
    const nlohmann::json& object = f.At(pointer);
    if (!object.is_object())
        throw Error(f.Where(pointer) + " is " + object.dump() + ", expected an object");
    return object;
}

// The value at `pointer` must be an object whose every key is one of `keys`.
void CheckKeys(const JsonFields& f, const std::string& pointer, const Keys& keys) {
    for (const auto& item : ObjectAt(f, pointer).items()) {
        if (std::find(keys.begin(), keys.end(), item.key()) == keys.end())
            throw Error(f.Where(Child(pointer, item.key())) +
                        " is not a key of a sistr diagnosis here; expected only " + Join(keys));
    }
}

// Every value of an enum numbered from 0 (Effect, Channel), in the order of its name table.
template <typename Enum, std::size_t N>
std::array<Enum, N> AllOf() {
    std::array<Enum, N> all{};
    for (std::size_t i = 0; i < N; ++i) all[i] = static_cast<Enum>(i);
    return all;
}

// A name from one of the name tables, or an Error naming the value and every accepted name.
template <typename Enum, std::size_t N>
Enum Named(const JsonFields& f, const std::string& pointer,
           std::optional<Enum> (*from_name)(std::string_view), const std::array<Enum, N>& all,
           std::string_view (*name_of)(Enum)) {
    const std::string name = f.Get<std::string>(pointer);
    if (const std::optional<Enum> value = from_name(name)) return *value;
    Keys accepted;
    for (Enum e : all) accepted.push_back(name_of(e));
    throw Error(f.Where(pointer) + " is " + f.At(pointer).dump() + ", expected one of " +
                Join(accepted));
}

std::optional<int> OptionalInt(const JsonFields& f, const std::string& pointer) {
    if (f.At(pointer).is_null()) return std::nullopt;
    return f.Get<int>(pointer);
}

// An object of numbers (null: NaN), e.g. stderr by parameter key.
std::map<std::string, double> Numbers(const JsonFields& f, const std::string& pointer) {
    std::map<std::string, double> numbers;
    for (const auto& item : ObjectAt(f, pointer).items())
        numbers[item.key()] = f.Get<double>(Child(pointer, item.key()));
    return numbers;
}

ChannelFit ReadChannelFit(const JsonFields& f, const std::string& pointer) {
    CheckKeys(f, pointer, kChannelFitKeys);
    return {f.Get<std::size_t>(pointer + "/n"), f.Get<double>(pointer + "/rms_m"),
            f.Get<double>(pointer + "/nll_per_sample")};
}

// The writer leaves "scans" out of a fit without scans; the gantry is always there.
ModelFit ReadFit(const JsonFields& f, const std::string& pointer) {
    CheckKeys(f, pointer, kFitKeys);
    ModelFit fit;
    fit.has_scans = f.Has(pointer + "/scans");
    if (fit.has_scans) fit.scans = ReadChannelFit(f, pointer + "/scans");
    fit.gantry = ReadChannelFit(f, pointer + "/gantry");
    return fit;
}

// A region's keys; the caller has checked that the object holds no others.
DiagnosisRegion ReadRegion(const JsonFields& f, const std::string& pointer) {
    DiagnosisRegion r;
    r.channel = Named(f, pointer + "/channel", &ChannelFromName, AllOf<Channel, kChannelCount>(),
                      &ChannelName);
    r.t0 = f.Get<double>(pointer + "/t0");
    r.t1 = f.Get<double>(pointer + "/t1");
    r.beam0 = OptionalInt(f, pointer + "/beam0");
    r.beam1 = OptionalInt(f, pointer + "/beam1");
    if (!f.At(pointer + "/axis").is_null()) r.axis = f.Get<std::string>(pointer + "/axis");
    r.what = f.Get<std::string>(pointer + "/what");
    return r;
}

// A fraction of variance (spec 6.1), in [0, 1].
double ReadFraction(const JsonFields& f, const std::string& pointer) {
    const double v = f.Get<double>(pointer);
    if (!(v >= 0.0 && v <= 1.0))
        throw Error(f.Where(pointer) + " is " + f.At(pointer).dump() +
                    ", expected a fraction of the residual variance in [0, 1]");
    return v;
}

// The parameters under the keys of effect.hpp's field table (and "axis" for a gantry effect);
// whole-number ones (beams) must be whole numbers, a text one with choices one of them.
EffectParams ReadParams(const JsonFields& f, const std::string& pointer, Effect effect) {
    EffectParams params = DefaultParams(effect);
    const std::vector<ParamValue> values = ParamValues(params);
    const std::vector<TextValue> texts = TextValues(params);
    Keys keys;
    if (AxisOf(params)) keys.push_back("axis");
    for (const TextValue& v : texts) keys.push_back(v.key);
    for (const ParamValue& v : values) keys.push_back(v.key);
    CheckKeys(f, pointer, keys);
    if (AxisOf(params))
        SetAxis(params,
                Named(f, pointer + "/axis", &sistr::AxisFromName, kAllAxes, &sistr::AxisName));
    for (const TextValue& v : texts) {
        const std::string key = Child(pointer, std::string(v.key));
        if (!SetTextValue(params, v.key, f.Get<std::string>(key)))
            throw Error(f.Where(key) + " is " + f.At(key).dump() + ", expected one of " +
                        Join(v.choices));
    }
    for (const ParamValue& v : values) {
        const std::string key = Child(pointer, std::string(v.key));
        SetParamValue(params, v.key,
                      v.integer ? static_cast<double>(f.Get<int>(key)) : f.Get<double>(key));
    }
    if (std::holds_alternative<EmpiricalParams>(params))
        ReadFraction(f, Child(pointer, "explained_fraction"));
    return params;
}

DiagnosedEffect ReadEffect(const JsonFields& f, const std::string& pointer,
                           std::size_t region_count) {
    CheckKeys(f, pointer, kEffectKeys);
    DiagnosedEffect e;
    const Effect effect =
        Named(f, pointer + "/name", &EffectFromName, AllOf<Effect, kEffectCount>(), &EffectName);
    e.params = ReadParams(f, pointer + "/params", effect);
    e.stderr_ = Numbers(f, pointer + "/stderr");
    e.region = OptionalInt(f, pointer + "/region");
    if (e.region && (*e.region < 0 || static_cast<std::size_t>(*e.region) >= region_count)) {
        throw Error(f.Where(pointer + "/region") + " is " + std::to_string(*e.region) +
                    ", expected null or the index of one of the " + std::to_string(region_count) +
                    " entries of /regions");
    }
    e.delta_bic = f.Get<double>(pointer + "/delta_bic");
    e.after = ReadFit(f, pointer + "/after");
    e.explanation = f.Get<std::string>(pointer + "/explanation");
    return e;
}

// nlohmann::json sorts an object's keys, but the stages' order is the pipeline's (the writer's
// ordered_json keeps it): timing_s's keys are taken from the file once more, in its order.
std::vector<StageTime> ReadTimings(const JsonFields& f, const std::filesystem::path& file) {
    const std::map<std::string, double> seconds = Numbers(f, "/timing_s");
    const std::string changed = file.string() + ": changed while it was read";
    std::vector<StageTime> timings;
    try {
        std::ifstream in(file);
        const nlohmann::ordered_json ordered = nlohmann::ordered_json::parse(in);
        for (const auto& item : ordered.at("timing_s").items()) {
            const auto stage = seconds.find(item.key());
            if (stage == seconds.end()) throw Error(changed);
            timings.push_back({stage->first, stage->second});
        }
    } catch (const nlohmann::json::exception& e) {
        throw Error(changed + " (" + e.what() + ")");
    }
    return timings;
}

}  // namespace

Diagnosis ReadDiagnosisJson(const std::filesystem::path& file) {
    const nlohmann::json root = recording::ReadJsonFile(file);
    if (!root.is_object())
        throw Error(file.string() + ": the document is of type " + root.type_name() +
                    ", expected an object (sistr-diagnosis/1)");
    const JsonFields f(root, file.string());
    CheckKeys(f, "", kTopKeys);
    if (f.Get<std::string>("/format") != kFormat)
        throw Error(f.Where("/format") + " is " + f.At("/format").dump() + ", expected \"" +
                    std::string(kFormat) + "\"");

    Diagnosis d;
    d.mismatch = f.Get<bool>("/mismatch");
    d.baseline = ReadFit(f, "/baseline");
    for (std::size_t i = 0; i < f.ArraySize("/regions"); ++i) {
        CheckKeys(f, Element("/regions", i), kRegionKeys);
        d.regions.push_back(ReadRegion(f, Element("/regions", i)));
    }
    for (std::size_t i = 0; i < f.ArraySize("/effects"); ++i)
        d.effects.push_back(ReadEffect(f, Element("/effects", i), d.regions.size()));
    Keys unexplained_keys = kRegionKeys;
    unexplained_keys.push_back("correlates");
    for (std::size_t i = 0; i < f.ArraySize("/unexplained"); ++i) {
        const std::string entry = Element("/unexplained", i);
        CheckKeys(f, entry, unexplained_keys);
        UnexplainedRegion u;
        u.region = ReadRegion(f, entry);
        const std::string correlates = entry + "/correlates";
        for (std::size_t k = 0; k < f.ArraySize(correlates); ++k) {
            const std::string c = Element(correlates, k);
            CheckKeys(f, c, kCorrelateKeys);
            u.correlates.push_back(
                {Named(f, c + "/variable", &VariableFromName,
                       AllOf<ResidualVariable, kResidualVariableCount>(), &VariableName),
                 ReadFraction(f, c + "/explained_fraction")});
        }
        u.what = u.region.what;  // the writer has one "what": diagnose sets both to it
        d.unexplained.push_back(u);
    }
    if (f.Has("/timing_s")) d.timings = ReadTimings(f, file);
    return d;
}

}  // namespace sistr::diagnose
