// Reads what the report's numbers are made from: the fields, rheology and fits of
// both flow families, through their verified manifests (io/stage_inputs).
#pragma once
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "io/h5_file.hpp"
#include "plot/model_parameters.hpp"
#include "plot/report_numbers.hpp"

namespace plot {

struct ReportInputs {
  std::vector<std::string> bin_fields, bin_rheology, incline_rheology, incline_fields;
  std::string fits_bin, fits_incline, published;  // paths (fits: .json or its manifest)
  std::string profile = "unknown";
};

// The control value of a case: D_o (bin) or theta (incline), from its config attribute.
double caseControl(const io::H5Reader& in);

// One rheology file's ROI mask, mean/I and mean/<q> of every q in `quantities`;
// throws naming the file and a missing dataset.
CaseRoi readCaseRoi(const std::string& input, const std::vector<std::string>& quantities);

// Everything reproducedNumbers needs; throws when a family's lists are empty.
ReportData readReportData(const ReportInputs& in);

// One case's resolved config (the "config" root attribute of its fields or rheology
// file) as the report's model parameters.
CaseParameters readCaseParameters(const std::string& input);

// The manifests among the inputs, for the provenance (program versions).
std::vector<std::string> inputManifests(const ReportInputs& in);

}  // namespace plot
