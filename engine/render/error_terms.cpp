#include "render/error_terms.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"

namespace voltra::render {

double richardsonFactor(double ratio, double order) { return 1.0 / (1.0 - std::pow(ratio, -order)); }

ErrorTerm scaledDifference(std::span<const float> a, std::span<const float> b, double factor) {
  if (a.size() != b.size() || a.size() % 4 != 0) fail("scaledDifference: images of different sizes");
  ErrorTerm term;
  term.reserve(a.size() / 4 * 3);
  for (std::size_t i = 0; i < a.size(); i += 4) {
    for (std::size_t c = 0; c < 3; ++c) term.push_back(factor * (double(a[i + c]) - double(b[i + c])));
  }
  return term;
}

ErrorSize sizeOf(const ErrorTerm& term) { return combinedSize({&term}, nullptr); }

ErrorSize combinedSize(const std::vector<const ErrorTerm*>& signedTerms, const ErrorTerm* noise,
                       ErrorSize independent) {
  std::size_t count = noise ? noise->size() : 0;
  for (const ErrorTerm* term : signedTerms) {
    if (count != 0 && term->size() != count) fail("combinedSize: terms of different sizes");
    count = term->size();
  }
  ErrorSize size;
  if (count == 0) return independent;
  double squares = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    double sum = 0.0;
    for (const ErrorTerm* term : signedTerms) sum += (*term)[i];
    const double n = noise ? (*noise)[i] : 0.0;
    squares += sum * sum + n * n;
    size.maxAbs = std::max(size.maxAbs, std::abs(sum) + std::abs(n));
  }
  size.rmse = std::sqrt(squares / double(count) + independent.rmse * independent.rmse);
  size.maxAbs += independent.maxAbs;
  return size;
}

}  // namespace voltra::render
