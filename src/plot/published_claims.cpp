#include "plot/published_claims.hpp"

#include <limits>
#include <stdexcept>

#include "io/number_text.hpp"

namespace plot {

std::vector<Claim> publishedClaims(const nlohmann::json& published) {
  const nlohmann::json list = io::atPath(published, "claims");
  if (!list.is_array()) throw std::runtime_error("published.json: 'claims' must be an array");
  std::vector<Claim> claims;
  for (const nlohmann::json& c : list) {
    Claim k;
    k.name = c.at("name").get<std::string>();
    const std::string where = "published.json claim '" + k.name + "'";
    if (!c.contains("source") || !c.contains("cite") || !c.contains("kind"))
      throw std::runtime_error(where + " needs source, kind and cite");
    k.source = c.at("source").get<std::string>();
    k.description = c.value("description", k.name);
    k.cite = c.at("cite").get<std::string>();
    k.claim.kind = parseClaimKind(c.at("kind").get<std::string>());
    if (k.claim.kind == ClaimKind::kRange) {
      const nlohmann::json range = c.at("range");
      if (!range.is_array() || range.size() != 2) throw std::runtime_error(where + ": range must be [lower, upper]");
      k.claim.lower = range[0].get<double>();
      k.claim.upper = range[1].get<double>();
    } else {
      if (!c.contains("value") || !c.at("value").is_number()) throw std::runtime_error(where + ": value must be a number");
      k.claim.value = c.at("value").get<double>();
    }
    const nlohmann::json tol = c.value("tolerance", nlohmann::json::object());
    k.claim.absolute_tolerance = tol.value("absolute", 0.0);
    k.claim.relative_tolerance = tol.value("relative", 0.0);
    if (k.claim.absolute_tolerance < 0 || k.claim.relative_tolerance < 0)
      throw std::runtime_error(where + ": tolerances must be >= 0");
    claims.push_back(k);
  }
  return claims;
}

double publishedValue(const nlohmann::json& published, const std::string& source) {
  for (const Claim& c : publishedClaims(published))
    if (c.source == source && c.claim.kind == ClaimKind::kValue) return c.claim.value;
  return std::numeric_limits<double>::quiet_NaN();
}

std::vector<Comparison> compareAll(const std::map<std::string, ReproducedNumber>& numbers,
                                   const std::vector<Claim>& claims) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Comparison> out;
  for (const Claim& c : claims) {
    const auto it = numbers.find(c.source);
    const ReproducedNumber r = it == numbers.end() ? ReproducedNumber{nan, nan, nan, nan} : it->second;
    out.push_back({c, r, compareWithPublished(c.claim, r)});
  }
  return out;
}

}  // namespace plot
