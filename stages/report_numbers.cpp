// report-numbers: fields, rheology and fits of both families + data/published.json ->
// the report's macro file, the verify table and Table 1 (doc/DESIGN.md Sec. 7). The numbers
// are made in src/plot (report_numbers, published_claims, report_tables,
// report_macros); this file wires.
#include <cmath>
#include <functional>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/cli.hpp"
#include "io/h5_file.hpp"
#include "io/manifest.hpp"
#include "io/number_text.hpp"
#include "io/stage_inputs.hpp"
#include "plot/deviation_diagnosis.hpp"
#include "plot/published_claims.hpp"
#include "plot/report_inputs.hpp"
#include "plot/report_macros.hpp"
#include "plot/report_numbers.hpp"
#include "plot/report_tables.hpp"

namespace {

const char* const kUsage =
    "report-numbers COMMAND [options]   (report-numbers COMMAND --help for each)\n"
    "\n"
    "The report's numbers from the pipeline's outputs (manifests, verified by sha256, or\n"
    "the .h5/.json themselves). Commands:\n"
    "  macros     the report's \\newcommand file and a gnuplot variable file\n"
    "  verify     reproduced against published numbers: text + LaTeX table\n"
    "  phi-table  Table 1: phi = phi_m - r I^s fit parameters (LaTeX + text)\n"
    "  protocols  the incline's correlations, steady state beside the paper's protocol\n"
    "  targets    the project's own targets (data/targets.json) against the continuum comparison\n"
    "  deviations what each deviating claim is due to, measured on the data\n";

const char* const kNumbersOptions =
    "  --bin-fields F...        fields of the bin cases (manifests or .h5; repeat the option)\n"
    "  --incline-fields F...    fields of the incline cases\n"
    "  --bin-rheology R...      rheology of the bin cases\n"
    "  --incline-rheology R...  rheology of the incline cases\n"
    "  --fits-bin FITS          bin fits (.json or its manifest)\n"
    "  --fits-incline FITS      incline fits\n"
    "  --published PATH         data/published.json\n"
    "  --profile NAME           the make profile (for the provenance)\n";

std::set<std::string> numbersOptions(std::set<std::string> more) {
  more.insert({"--bin-fields", "--incline-fields", "--bin-rheology", "--incline-rheology", "--fits-bin",
               "--fits-incline", "--published", "--profile"});
  return more;
}

io::CommandLine parseSub(int argc, char** argv, const std::string& usage, std::set<std::string> valued) {
  return io::CommandLine(argc - 1, argv + 1, usage, std::move(valued));
}

plot::ReportInputs reportInputs(const io::CommandLine& cli) {
  plot::ReportInputs in;
  in.bin_fields = cli.getAll("--bin-fields");
  in.incline_fields = cli.getAll("--incline-fields");
  in.bin_rheology = cli.getAll("--bin-rheology");
  in.incline_rheology = cli.getAll("--incline-rheology");
  in.fits_bin = cli.get("--fits-bin");
  in.fits_incline = cli.get("--fits-incline");
  in.published = cli.get("--published");
  in.profile = cli.get("--profile", "unknown");
  return in;
}

// Every claim of published.json beside the reproduced number it names.
std::vector<plot::Comparison> comparisons(const plot::ReportData& data, const plot::ReportInputs& in) {
  return plot::compareAll(plot::reproducedNumbers(data), plot::publishedClaims(io::readJsonFile(in.published)));
}

int verify(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      std::string("report-numbers verify --out VERIFY.txt --latex TABLE.tex [options]\n"
                  "Compares every claim of published.json with the reproduced number it names and\n"
                  "writes a pass/deviation table (printed too). A deviation is listed, never hidden; a\n"
                  "number from a fit whose goodness verdict is poor is marked (poor fit); a claim without a\n"
                  "reproduced number is MISSING (`make verify` fails on one). The exit status is 1 when\n"
                  "an input is missing or unreadable.\n") + kNumbersOptions,
      numbersOptions({"--out", "--latex"}));
  const plot::ReportInputs in = reportInputs(cli);
  const plot::ReportData data = plot::readReportData(in);
  const std::vector<plot::Comparison> rows = comparisons(data, in);
  const plot::TextAndLatex table = plot::verifyTable(rows, in.profile);
  io::writeTextAtomically(cli.get("--out"), table.text);
  io::writeTextAtomically(cli.get("--latex"), table.latex);
  std::cout << table.text;
  return 0;
}

int deviations(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      std::string("report-numbers deviations --out DEVIATIONS.txt --latex TABLE.tex [options]\n"
                  "       [--literal-incline-rheology R...]\n"
                  "For every claim of published.json that deviates, what it is due to, measured: an ROI\n"
                  "maximum row by row from the region's edges (and, for the incline, under the paper's\n"
                  "protocol: --literal-incline-rheology, from make PROTOCOL=literal), a range of single\n"
                  "boxes beside the means of 10 bins of I, fit parameters by the published curve beside\n"
                  "the fitted one over the points (src/plot/deviation_diagnosis.hpp gives the rules).\n") +
          kNumbersOptions,
      numbersOptions({"--out", "--latex", "--literal-incline-rheology"}));
  const plot::ReportInputs in = reportInputs(cli);
  const plot::ReportData data = plot::readReportData(in);
  plot::DiagnosisInputs d;
  d.data = &data;
  for (const std::string& r : cli.getAll("--literal-incline-rheology")) d.literal_incline_roi.push_back(plot::readCaseRoi(r, {}));
  d.fit_points = plot::curveFitPoints(data);
  const std::vector<plot::Comparison> rows = comparisons(data, in);
  const plot::TextAndLatex table = plot::deviationTable(plot::diagnoseDeviations(rows, d), in.profile);
  io::writeTextAtomically(cli.get("--out"), table.text);
  io::writeTextAtomically(cli.get("--latex"), table.latex);
  return 0;
}

// members per case of a family: num_runs of its first file ("0" when it has none)
std::string runsText(const std::vector<std::string>& files) {
  if (files.empty()) return "0";
  return io::formatNumber(io::H5Reader(io::resolveH5(files.front())).readScalar("num_runs"));
}

int macros(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      std::string("report-numbers macros --out NUMBERS.tex --gnuplot VARS.gp [options]\n"
                  "Writes \\newcommand{\\rep...}{value} for every reproduced number (mass rates, every\n"
                  "fit parameter and its se, ROI statistics), \\pub... for every published value,\n"
                  "verify counts, the provenance (profile, runs, program version), the model and\n"
                  "protocol of each family from the resolved config its fields record (\\bin...,\n"
                  "\\incline..., and \\model... for what both share); and the fit\n"
                  "parameters as gnuplot variables (family_fit_param, ..._se).\n") + kNumbersOptions,
      numbersOptions({"--out", "--gnuplot"}));
  const plot::ReportInputs in = reportInputs(cli);
  plot::MacroInputs m;
  m.data = plot::readReportData(in);
  m.claims = plot::publishedClaims(io::readJsonFile(in.published));
  m.profile = in.profile;
  std::set<std::string> versions;
  for (const std::string& path : plot::inputManifests(in)) versions.insert(io::readVerifiedManifest(path).version);
  m.program_versions.assign(versions.begin(), versions.end());
  m.num_incline_runs = runsText(in.incline_fields);
  // an incline without fields gives its model and protocol from its rheology
  const std::vector<std::string>& incline_files = in.incline_fields.empty() ? in.incline_rheology : in.incline_fields;
  for (const std::string& f : in.bin_fields) m.bin_cases.push_back(plot::readCaseParameters(f));
  for (const std::string& f : incline_files) m.incline_cases.push_back(plot::readCaseParameters(f));
  m.bin_runs = io::H5Reader(io::resolveH5(in.bin_fields.front())).readScalar("num_runs");
  m.num_bin_runs = io::formatNumber(m.bin_runs);  // read once: readReportData required a bin field
  m.incline_runs = io::H5Reader(io::resolveH5(incline_files.front())).readScalar("num_runs");
  const io::H5Reader bin_rheology(io::resolveH5(in.bin_rheology.front()));
  if (bin_rheology.hasString("transform_config"))
    m.bin_transform_config = nlohmann::json::parse(bin_rheology.readString("transform_config"));
  m.num_bin_cases = in.bin_fields.size();
  m.num_incline_cases = in.incline_rheology.size();
  const plot::MacroFiles files = plot::reportMacros(m);
  io::writeTextAtomically(cli.get("--out"), files.latex);
  io::writeTextAtomically(cli.get("--gnuplot"), files.gnuplot);
  return 0;
}

int phiTable(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "report-numbers phi-table --fits-bin FITS --fits-incline FITS --published data/published.json\n"
      "                         --latex TABLE.tex --text TABLE.txt\n"
      "Table 1 of the paper: phi = phi_m - r I^s fitted (value +- se) beside the published values.",
      {"--fits-bin", "--fits-incline", "--published", "--latex", "--text"});
  const plot::TextAndLatex table =
      plot::phiTable(io::readJsonFile(io::resolveJson(cli.get("--fits-bin"))),
                     io::readJsonFile(io::resolveJson(cli.get("--fits-incline"))),
                     plot::publishedClaims(io::readJsonFile(cli.get("--published"))));
  io::writeTextAtomically(cli.get("--text"), table.text);
  io::writeTextAtomically(cli.get("--latex"), table.latex);
  return 0;
}

int protocols(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "report-numbers protocols [--steady FITS] [--literal FITS] --published data/published.json\n"
      "                         --latex TABLE.tex --text TABLE.txt\n"
      "The incline's correlations from the steady state (--steady: build/<profile>/fits/incline.json)\n"
      "beside those from the paper's protocol (--literal: build/<profile>-literal/fits/incline.json,\n"
      "when make PROTOCOL=literal has made it), value +- se (chi2/dof), and the published values;\n"
      "a protocol not given is shown as not run (at least one is needed).",
      {"--steady", "--literal", "--published", "--latex", "--text"});
  auto fitsOf = [&](const std::string& option) {
    return cli.has(option) ? io::readJsonFile(io::resolveJson(cli.get(option))) : nlohmann::json(nullptr);
  };
  if (!cli.has("--steady") && !cli.has("--literal")) cli.fail("give --steady FITS, --literal FITS or both");
  const plot::TextAndLatex table = plot::protocolTable(fitsOf("--steady"), fitsOf("--literal"),
                                                       plot::publishedClaims(io::readJsonFile(cli.get("--published"))));
  io::writeTextAtomically(cli.get("--text"), table.text);
  io::writeTextAtomically(cli.get("--latex"), table.latex);
  return 0;
}

int targets(int argc, char** argv) {
  const io::CommandLine cli = parseSub(argc, argv,
      "report-numbers targets --targets data/targets.json --numbers CONTINUUM_NUMBERS.json --profile NAME\n"
      "                       --out TARGETS.txt --latex TARGETS.tex\n"
      "The project's own claims (data/targets.json: the continuum's discharge within 10 % of the DEM's, its\n"
      "inclined profile within 5 % in the bulk) against the numbers continuum-compare --numbers\n"
      "wrote; a number it could not measure (a system not solved) is MISSING here, but `make\n"
      "verify` gates only the published claims.",
      {"--targets", "--numbers", "--profile", "--out", "--latex"});
  std::map<std::string, plot::ReproducedNumber> numbers;
  const nlohmann::json measured = io::readJsonFile(cli.get("--numbers"));
  for (const auto& [key, value] : measured.items())
    numbers[key] = {io::numberOrNaN(value), std::nan(""), std::nan(""), std::nan("")};
  const std::vector<plot::Comparison> rows =
      plot::compareAll(numbers, plot::publishedClaims(io::readJsonFile(cli.get("--targets"))));
  const plot::TextAndLatex table = plot::verifyTable(rows, cli.get("--profile", "unknown"), "the project's targets");
  io::writeTextAtomically(cli.get("--out"), table.text);
  io::writeTextAtomically(cli.get("--latex"), table.latex);
  std::cout << table.text;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::map<std::string, std::function<int(int, char**)>> commands = {
      {"macros", macros}, {"verify", verify}, {"phi-table", phiTable}, {"protocols", protocols},
      {"targets", targets}, {"deviations", deviations}};
  return io::runSubCommand("report-numbers", kUsage, commands, argc, argv);
}
