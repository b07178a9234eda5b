// The claims of data/published.json (doc/DESIGN.md Sec. 7) and each one beside the
// reproduced number it names by its "source".
#pragma once
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "plot/published_comparison.hpp"

namespace plot {

struct Claim {
  std::string name, source, description, cite;
  PublishedClaim claim;
};

// Every claim; throws naming the claim whose source, kind, cite, value, range or
// tolerance is missing or malformed.
std::vector<Claim> publishedClaims(const nlohmann::json& published);
// The published value of the value-kind claim whose source is `source`, NaN if none.
double publishedValue(const nlohmann::json& published, const std::string& source);

struct Comparison {
  Claim claim;
  ReproducedNumber reproduced;
  Verdict verdict;
};

// Each claim against numbers[claim.source]; a source with no number is missing (NaN).
std::vector<Comparison> compareAll(const std::map<std::string, ReproducedNumber>& numbers,
                                   const std::vector<Claim>& claims);

}  // namespace plot
