// continuum-compare: the continuum solution beside the DEM it models (doc/DESIGN.md Sec. 10) ->
// the comparison's plot data, its summary and its macro file. The comparison is made
// in src/plot/continuum_comparison; this file wires.
#include <cmath>
#include <filesystem>
#include <iostream>
#include <string>

#include "io/atomic_file.hpp"
#include "io/cli.hpp"
#include "io/stage_inputs.hpp"
#include "plot/continuum_comparison.hpp"

namespace {

const char* const kUsage =
    "continuum-compare --continuum CONTINUUM.h5|.manifest.json --bin-fields F... --bin-rheology R...\n"
    "                  --incline-rheology R... --out-dir DIR --macros FILE.tex\n"
    "                  [--published data/published.json] [--seeds N] [--numbers FILE.json]\n"
    "                  [--incline-fits FITS.json|.manifest.json]\n"
    "The continuum solution (the `continuum` stage) beside the DEM it models. Repeat\n"
    "--bin-fields, --bin-rheology, --incline-rheology once per case; bin cases pair by D_o,\n"
    "incline cases with the continuum angle they equal. Writes to DIR (CASE = input file stem):\n"
    "  continuum_vs_dem_mass_rate.dat        D_o continuum DEM DEM_se paper\n"
    "  continuum_vs_dem_outlet_CASE.dat      x v_y(continuum) v_y(DEM) se  at the lowest DEM row\n"
    "  continuum_vs_dem_centreline_CASE.dat  y v_y(continuum) v_y(DEM) se  at x = 0 (both\n"
    "                                        interpolated linearly between columns)\n"
    "  speed_map_continuum_CASE.dat          continuum |v| on the DEM grid ('x y |v|' blocks;\n"
    "                                        bilinear, x periodic, NaN outside its rows)\n"
    "  speed_map_dem_CASE.dat                DEM mean/speed of the rheology file\n"
    "  streamlines_continuum_CASE.dat        streamlines of the continuum (N seeds, default 15,\n"
    "                                        3 below the lower of its top row and the DEM surface)\n"
    "  continuum_vs_dem_profile_CASE.dat     incline: index 0 DEM 'y-y_base v_x se' (x-average of\n"
    "                                        mean/v_x), index 1 continuum 'y v_x'\n"
    "  continuum_vs_dem_summary.txt          all the numbers\n"
    "and FILE.tex: \\contMassRateD<D>, \\contDemMassRateD<D> (+ Se), \\contMassRateRatioD<D>,\n"
    "\\contMaxRelSpeedDiff and \\contMeanRelSpeedDiff (|v_c - v_d| / v_d over the DEM region of\n"
    "interest of every outlet; per outlet with the suffix D<D>, with \\contMedianRelSpeedDiffD<D>,\n"
    "\\contMaxRelPressureDiffD<D> and \\contMedianRelPressureDiffD<D>: the law's P = tr(sigma)/3 against the\n"
    "DEM's mean/P), \\contSurfaceVelocityA<theta>\n"
    "and \\contDemSurfaceVelocityA<theta> (digits spelled, as report-numbers macros names them);\n"
    "--numbers FILE.json: the comparison's numbers by key (continuum.mass_rate_ratio_D<D>,\n"
    "continuum.jop_mass_rate_ratio_D<D>, continuum.speed_median_rel_diff_D<D>,\n"
    "continuum.pressure_median_rel_diff_D<D>, continuum.bulk_max_rel_diff_A<theta>; null: not measured).\n"
    "--incline-fits: the incline's fits; the law's miss of each angle's own points in 1/eta_hat and\n"
    "P_y'/P (\\contLawMissEtaHatA<theta>, \\contLawMissRatioA<theta>) and the continuum/DEM ratio of v_s they\n"
    "predict (\\contPredictedSurfaceRatioA<theta>, beside \\contObservedSurfaceRatioA<theta>).";

}  // namespace

int main(int argc, char** argv) {
  const io::CommandLine cli(argc, argv, kUsage,
                            {"--continuum", "--bin-fields", "--bin-rheology", "--incline-rheology", "--out-dir",
                             "--macros", "--published", "--seeds", "--numbers", "--incline-fits"});
  try {
    plot::ContinuumCompareInputs in;
    in.continuum = cli.get("--continuum");
    in.bin_fields = cli.getAll("--bin-fields");
    in.bin_rheology = cli.getAll("--bin-rheology");
    in.incline_rheology = cli.getAll("--incline-rheology");
    if (cli.has("--incline-fits")) in.incline_fits = cli.get("--incline-fits");
    if (cli.has("--published")) in.published = io::readJsonFile(cli.get("--published"));
    const long long seeds = cli.getInteger("--seeds", 15);
    if (seeds < 1) cli.fail("--seeds = " + std::to_string(seeds) + " must be >= 1");
    in.seeds = static_cast<std::size_t>(seeds);
    const std::filesystem::path dir = cli.get("--out-dir");
    if (!std::filesystem::is_directory(dir)) cli.fail("--out-dir " + dir.string() + " is not a folder");
    const plot::ContinuumComparison result = plot::compareContinuum(in);
    for (const auto& [name, text] : result.files) io::writeTextAtomically((dir / name).string(), text);
    io::writeTextAtomically((dir / "continuum_vs_dem_summary.txt").string(), result.summary);
    io::writeTextAtomically(cli.get("--macros"), result.macros);
    if (cli.has("--numbers")) {  // for report-numbers targets: NaN as null
      nlohmann::json numbers = nlohmann::json::object();
      for (const auto& [key, value] : result.numbers)
        numbers[key] = std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
      io::writeTextAtomically(cli.get("--numbers"), numbers.dump(2) + "\n");
    }
    std::cout << result.summary;
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "error: continuum-compare: " << e.what() << "\n";
    return 1;
  }
}
