// sistr diagnose through the real binary: recordings that follow the nominal model (the project's
// clear-air characterisation, and as a conformance test those written outside the project) come
// out without a mismatch; the seed paper's smoke characterisation, diagnosed
// against the clear-air nominal model, names the obscurant and estimates its visibility; bad
// input is an error naming the file. (The concealed-effect catalogue is tests/diagnose/.)
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_support.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

nlohmann::json ReadJson(const std::filesystem::path& file) {
    std::ifstream in(file);
    return nlohmann::json::parse(in);
}

void ExpectNoMismatch(const std::filesystem::path& recording) {
    SCOPED_TRACE(recording.string());
    const TempDir dir("diagnose-null");
    const auto out = dir / "d.json";
    const CommandResult run = RunSistr({"diagnose", recording.string(), "--json", out.string()});
    ASSERT_EQ(run.status, 0) << run.err;
    const auto d = ReadJson(out);
    EXPECT_EQ(d["format"], "sistr-diagnosis/1");
    EXPECT_FALSE(d["mismatch"].get<bool>()) << run.out;
    EXPECT_TRUE(d["effects"].empty());
    EXPECT_TRUE(d["regions"].empty());
    // The range noise, plus what the encoders' noise does at grazing beams (boxes-x).
    EXPECT_GT(d["baseline"]["scans"]["rms_m"].get<double>(), 0.010);
    EXPECT_LT(d["baseline"]["scans"]["rms_m"].get<double>(), 0.020);
}

TEST(CliDiagnose, TheClearAirCharacterisationThatFollowsTheNominalModelHasNoMismatch) {
    const TempDir dir("diagnose-clear");
    ASSERT_EQ(RecordClearCharacterisation(dir / "rec").status, 0);
    ExpectNoMismatch(dir / "rec");
}

// Conformance: recordings an independent implementation of the spec wrote.
TEST(CliDiagnose, OutsideRecordingsThatFollowTheNominalModelHaveNoMismatch) {
    SISTR_SKIP_WITHOUT_SHARED("examples/independent");
    for (const char* name : {"null-boxes-x", "null-characterisation-3m"})
        ExpectNoMismatch(IndependentExample(name));
}

// --try-all-effects fits every effect although no region departs; a null recording still has no
// mismatch (nothing clears the BIC margin). Without the flag nothing is fitted.
TEST(CliDiagnose, TryAllEffectsFitsEveryEffectOnANullRecordingAndStillFindsNoMismatch) {
    const TempDir dir("diagnose-try-all");
    ASSERT_EQ(RecordClearCharacterisation(dir / "rec").status, 0);
    const std::string rec = (dir / "rec").string();
    const auto out = dir / "d.json";
    const CommandResult plain = RunSistr({"diagnose", rec, "--json", out.string(), "--verbose"});
    ASSERT_EQ(plain.status, 0) << plain.err;
    EXPECT_EQ(plain.err.find("estimated delta BIC"), std::string::npos) << plain.err;
    const CommandResult all =
        RunSistr({"diagnose", rec, "--json", out.string(), "--verbose", "--try-all-effects"});
    ASSERT_EQ(all.status, 0) << all.err;
    for (const char* effect :
         {"range_bias", "range_scale", "noise_level", "pose_latency", "mount_misalignment"}) {
        EXPECT_NE(all.err.find(std::string("fitted ") + effect), std::string::npos)
            << effect << "\n"
            << all.err;
    }
    const auto d = ReadJson(out);
    EXPECT_FALSE(d["mismatch"].get<bool>()) << all.out;
    EXPECT_TRUE(d["effects"].empty()) << all.out;
}

TEST(CliDiagnose, TheSmokeCharacterisationNamesTheObscurantAndItsVisibility) {
    const TempDir dir("diagnose-smoke");
    const auto rec = dir / "rec";
    ASSERT_EQ(RunSistr({"run", ExamplePath("characterisation_smoke.yaml").string(), "--out",
                        rec.string(), "--no-store"})
                  .status,
              0);
    const auto out = dir / "d.json";
    const CommandResult run = RunSistr(
        {"diagnose", rec.string(), "--json", out.string(), "--report", (dir / "report").string()});
    ASSERT_EQ(run.status, 0) << run.err;
    const auto d = ReadJson(out);
    EXPECT_TRUE(d["mismatch"].get<bool>());
    ASSERT_FALSE(d["effects"].empty()) << run.out;
    const auto& e = d["effects"][0];
    EXPECT_EQ(e["name"], "obscurant") << run.out;
    // The experiment's smoke: visibility 15 m (seed paper section 3.3).
    EXPECT_GT(e["params"]["visibility_m"].get<double>(), 7.5) << run.out;
    EXPECT_LT(e["params"]["visibility_m"].get<double>(), 30.0) << run.out;
    EXPECT_LT(e["delta_bic"].get<double>(), 0.0);
    EXPECT_LT(e["after"]["scans"]["nll_per_sample"].get<double>(),
              d["baseline"]["scans"]["nll_per_sample"].get<double>());
    EXPECT_NE(run.out.find("smoke"), std::string::npos) << run.out;
    EXPECT_TRUE(std::filesystem::exists(dir / "report/diagnosis.html"));
}

TEST(CliDiagnose, ADescentThroughSmokeClearedByDownwashNamesBoth) {
    const TempDir dir("diagnose-downwash");
    const auto rec = dir / "rec";
    ASSERT_EQ(RunSistr({"run", ExamplePath("descent_downwash.yaml").string(), "--out", rec.string(),
                        "--no-store"})
                  .status,
              0);
    const auto out = dir / "d.json";
    const CommandResult run = RunSistr({"diagnose", rec.string(), "--json", out.string()});
    ASSERT_EQ(run.status, 0) << run.err;
    const auto d = ReadJson(out);
    ASSERT_GE(d["effects"].size(), 2u) << run.out;
    EXPECT_EQ(d["effects"][0]["name"], "obscurant") << run.out;
    EXPECT_EQ(d["effects"][1]["name"], "downwash_clearing") << run.out;
    // The clear sector lies inside the 25 deg cone (the clearing fades towards its surface).
    const double half = d["effects"][1]["params"]["half_angle_deg"].get<double>();
    EXPECT_GT(half, 1.0) << run.out;
    EXPECT_LT(half, 25.0) << run.out;
}

// `from` with every return of scans.csv (mm) moved by offset_mm(beam): range errors the recording
// writer never made. No-returns (0) stay.
void CopyWithRangeError(const std::filesystem::path& from, const std::filesystem::path& to,
                        const std::function<int(int beam)>& offset_mm) {
    std::filesystem::copy(from, to);
    std::ifstream in(from / "scans.csv");
    std::ofstream out(to / "scans.csv");
    std::string line;
    std::getline(in, line);
    out << line << "\n";
    while (std::getline(in, line)) {
        std::size_t at = line.find(',');
        std::string changed = line.substr(0, at);
        for (int beam = 0; at != std::string::npos; ++beam) {
            const std::size_t next = line.find(',', at + 1);
            const int mm = std::stoi(line.substr(at + 1, next - at - 1));
            changed += ',';
            changed += std::to_string(mm > 0 ? mm + offset_mm(beam) : mm);
            at = next;
        }
        out << changed << "\n";
    }
}

// Every return `offset_mm` long, on a carriage that holds still at 3 m.
void CopyWithRangeOffset(const std::filesystem::path& from, const std::filesystem::path& to,
                         int offset_mm) {
    CopyWithRangeError(from, to, [offset_mm](int) { return offset_mm; });
}

// Every return off by amplitude * sin(2 pi beam / period): a pattern across the beams that none
// of spec 6's effects makes (a mirror's facet error, say).
void CopyWithBeamPattern(const std::filesystem::path& from, const std::filesystem::path& to,
                         double amplitude_mm, double period_beams) {
    CopyWithRangeError(from, to, [=](int beam) {
        return static_cast<int>(
            std::lround(amplitude_mm * std::sin(2.0 * M_PI * beam / period_beams)));
    });
}

nlohmann::json DiagnoseWith(const std::filesystem::path& rec, const std::filesystem::path& out,
                            const std::string& model = "") {
    std::vector<std::string> args{"diagnose", rec.string(), "--json", out.string()};
    if (!model.empty()) args.insert(args.end(), {"--model", model});
    const CommandResult run = RunSistr(args);
    EXPECT_EQ(run.status, 0) << run.err;
    return ReadJson(out);
}

std::vector<std::string> EffectNames(const nlohmann::json& d) {
    std::vector<std::string> names;
    for (const auto& e : d["effects"]) names.push_back(e["name"]);
    return names;
}

// An 8 mm offset at a constant 3 m is as much a range scale (+0.27 %) as a bias, and the built-in
// model names the scale; a model file whose smallest scale named is above it names the bias
// instead, and one that also raises the smallest bias named above 8 mm names neither and leaves
// the region unexplained. Each step changes one key of the file.
TEST(CliDiagnose, AModelFileWithOneThresholdRaisedChangesWhatIsNamed) {
    const TempDir dir("diagnose-model");
    ASSERT_EQ(RecordClearCharacterisation(dir / "clear").status, 0);
    CopyWithRangeOffset(dir / "clear", dir / "rec", 8);
    const auto out = dir / "d.json";

    const auto built_in = DiagnoseWith(dir / "rec", out);
    ASSERT_EQ(EffectNames(built_in), std::vector<std::string>{"range_scale"});
    EXPECT_NEAR(built_in["effects"][0]["params"]["scale"].get<double>(), 0.008 / 3.0, 0.0005);

    const auto scale = dir.Write("scale.yaml", "diagnose:\n  min_effect:\n    scale: 0.005\n");
    const auto bias_named = DiagnoseWith(dir / "rec", out, scale.string());
    ASSERT_EQ(EffectNames(bias_named), std::vector<std::string>{"range_bias"});
    EXPECT_NEAR(bias_named["effects"][0]["params"]["bias_m"].get<double>(), 0.008, 0.001);

    const auto both =
        dir.Write("both.yaml", "diagnose:\n  min_effect:\n    scale: 0.005\n    bias_m: 0.012\n");
    const auto none_named = DiagnoseWith(dir / "rec", out, both.string());
    EXPECT_TRUE(none_named["effects"].empty()) << none_named.dump(2);
    EXPECT_TRUE(none_named["mismatch"].get<bool>());
    EXPECT_EQ(none_named["unexplained"].size(), 1u) << none_named.dump(2);
}

// Spec 6.1 end to end: a 25 mm error repeating every 20 beams on the clear-air sheet (its 39
// beams: two periods, antisymmetric about the middle beam, so neither range nor incidence can
// stand for it) is no effect of the table. The diagnosis names none, noise_level least of all
// (a wider noise explains a pattern too, but far less), and models it as an empirical term on
// the beam: the period found, the fit back to the nominal noise, the region left unexplained
// with beam its strongest correlate (0.72 = 312 / (312 + 123) mm^2 expected), and the report
// draws the residual against the beam.
TEST(CliDiagnose, APeriodicErrorAcrossTheBeamsIsAnEmpiricalTermOnTheBeamAndNoNamedEffect) {
    const TempDir dir("diagnose-empirical");
    ASSERT_EQ(RecordClearCharacterisation(dir / "clear").status, 0);
    CopyWithBeamPattern(dir / "clear", dir / "rec", 25.0, 20.0);
    const auto out = dir / "d.json";
    const CommandResult run = RunSistr({"diagnose", (dir / "rec").string(), "--json", out.string(),
                                        "--report", (dir / "report").string()});
    ASSERT_EQ(run.status, 0) << run.err;
    const auto d = ReadJson(out);
    ASSERT_EQ(EffectNames(d), std::vector<std::string>{"empirical"}) << run.out;
    const auto& e = d["effects"][0];
    EXPECT_EQ(e["params"]["variable"], "beam") << run.out;
    const std::string form = e["params"]["form"];
    EXPECT_EQ(form.rfind("Fourier series in beam, period ", 0), 0u) << form;
    const double period =
        std::stod(form.substr(std::string("Fourier series in beam, period ").size()));
    EXPECT_NEAR(period, 20.0, 0.3) << form;
    EXPECT_NEAR(e["params"]["rms_m"].get<double>(), 0.025 / std::sqrt(2.0), 0.002);
    EXPECT_LT(e["delta_bic"].get<double>(), -1000.0);
    const double before = d["baseline"]["scans"]["rms_m"], after = e["after"]["scans"]["rms_m"];
    EXPECT_LT(after, before);
    EXPECT_NEAR(after, 0.0111, 0.001);  // the nominal noise
    EXPECT_NE(e["explanation"].get<std::string>().find("not a named physical cause"),
              std::string::npos);
    ASSERT_EQ(d["unexplained"].size(), 1u) << run.out;
    const auto& strongest = d["unexplained"][0]["correlates"][0];
    EXPECT_EQ(strongest["variable"], "beam");
    EXPECT_NEAR(strongest["explained_fraction"].get<double>(), 0.72, 0.05);
    EXPECT_LT(d["unexplained"][0]["correlates"][1]["explained_fraction"].get<double>(), 0.05);
    EXPECT_EQ(PngSize(dir / "report/empirical_1_beam.png"), std::make_pair(1000, 560));
    EXPECT_NE(ReadText(dir / "report/diagnosis.html").find("empirical_1_beam.png"),
              std::string::npos);
}

// Issue 22 part 1: a noise level needs residuals that are noise. The same 25 mm beam pattern,
// with the empirical term switched off by a model file (no term can then explain it first):
// noise_level gains BIC (-25,190 at the first round, docs/diagnose.md 4a) but the beam explains
// 0.72 of the residual, so it is not named, and both --verbose and the summary say why.
TEST(CliDiagnose, APeriodicErrorAcrossTheBeamsIsNotNamedNoiseLevelAndTheOutputSaysWhy) {
    const TempDir dir("diagnose-not-noise");
    ASSERT_EQ(RecordClearCharacterisation(dir / "clear").status, 0);
    CopyWithBeamPattern(dir / "clear", dir / "rec", 25.0, 20.0);
    const auto no_term =
        dir.Write("no_term.yaml", "diagnose:\n  empirical:\n    min_explained_fraction: 0.99\n");
    const auto out = dir / "d.json";
    const CommandResult run =
        RunSistr({"diagnose", (dir / "rec").string(), "--json", out.string(), "--model",
                  no_term.string(), "--verbose", "--report", (dir / "report").string()});
    ASSERT_EQ(run.status, 0) << run.err;
    const auto d = ReadJson(out);
    for (const std::string& name : EffectNames(d)) EXPECT_NE(name, "noise_level") << run.out;
    EXPECT_TRUE(d["mismatch"].get<bool>());
    const std::string said = run.out + run.err;
    EXPECT_NE(said.find("candidate noise_level: not named: the residual is not noise: a smooth "
                        "function of beam explains"),
              std::string::npos)
        << said;
    EXPECT_NE(said.find("not named: noise_level (estimated delta BIC"), std::string::npos) << said;
    EXPECT_NE(ReadText(dir / "report/diagnosis.html").find("Candidates not named"),
              std::string::npos);
}

TEST(CliDiagnose, AModelFileWithAnUnknownKeyIsRefusedNamingFileLineAndKey) {
    const TempDir dir("diagnose-model-bad");
    ASSERT_EQ(RecordClearCharacterisation(dir / "rec").status, 0);
    const auto model = dir.Write("m.yaml", "diagnose:\n  min_efect:\n    bias_m: 0.01\n");
    const CommandResult run = RunSistr({"diagnose", (dir / "rec").string(), "--json",
                                        (dir / "d.json").string(), "--model", model.string()});
    EXPECT_EQ(run.status, 1);
    EXPECT_NE(run.err.find(model.string() + ":2: diagnose.min_efect: unknown key"),
              std::string::npos)
        << run.err;
}

TEST(CliDiagnose, BadInputIsAnErrorNamingTheFile) {
    const TempDir dir("diagnose-bad");
    const auto clear = dir / "clear";
    ASSERT_EQ(RecordClearCharacterisation(clear).status, 0);
    const auto copy = dir / "rec";
    std::filesystem::copy(clear, copy);
    // A rig recording (6-DOF) without a scene has nothing to predict its scans from.
    std::ifstream in(copy / "recording.json");
    auto meta = nlohmann::json::parse(in);
    in.close();
    meta.erase("scene");
    std::ofstream(copy / "recording.json") << meta.dump();
    CommandResult run = RunSistr({"diagnose", copy.string(), "--json", (dir / "d.json").string()});
    EXPECT_EQ(run.status, 1);
    EXPECT_NE(run.err.find("recording.json: field 'scene'"), std::string::npos) << run.err;
    // NaN in gantry.csv.
    const auto nan = dir / "nan";
    std::filesystem::copy(clear, nan);
    {
        std::ifstream g(nan / "gantry.csv");
        std::string header, first, rest, line;
        std::getline(g, header);
        std::getline(g, first);
        while (std::getline(g, line)) rest += line + "\n";
        first = first.substr(0, first.find(',')) + ",nan" +
                first.substr(first.find(',', first.find(',') + 1));
        std::ofstream(nan / "gantry.csv") << header << "\n" << first << "\n" << rest;
    }
    run = RunSistr({"diagnose", nan.string(), "--json", (dir / "d.json").string()});
    EXPECT_EQ(run.status, 1);
    EXPECT_NE(run.err.find("gantry.csv"), std::string::npos) << run.err;
    EXPECT_NE(run.err.find("line 2"), std::string::npos) << run.err;
    // Too short to decide.
    const auto short_rec = dir / "short";
    std::filesystem::copy(clear, short_rec);
    {
        std::ifstream s(short_rec / "scans.csv");
        std::string line, kept;
        for (int i = 0; i < 6 && std::getline(s, line); ++i) kept += line + "\n";
        std::ofstream(short_rec / "scans.csv") << kept;
    }
    run = RunSistr({"diagnose", short_rec.string(), "--json", (dir / "d.json").string()});
    EXPECT_EQ(run.status, 1);
    EXPECT_NE(run.err.find("too short to decide"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace sistr::testing
