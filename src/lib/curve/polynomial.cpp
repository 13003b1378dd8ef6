#include "curve/polynomial.hpp"

#include <algorithm>
#include <cmath>

namespace scriptmotion {

double Polynomial::operator()(double x) const {
    double v = 0;
    for (int k = degree; k >= 0; --k) v = v * x + c[k];
    return v;
}

Polynomial Polynomial::derivative() const {
    Polynomial d;
    d.degree = degree - 1;
    for (int k = 1; k <= degree; ++k) d.c[k - 1] = k * c[k];
    return d;
}

Polynomial operator*(const Polynomial& a, const Polynomial& b) {
    Polynomial r;
    if (a.degree < 0 || b.degree < 0) return r;
    r.degree = std::min(a.degree + b.degree, Polynomial::kCapacity - 1);
    for (int i = 0; i <= a.degree; ++i)
        for (int j = 0; j <= b.degree && i + j < Polynomial::kCapacity; ++j) r.c[i + j] += a.c[i] * b.c[j];
    return r;
}

Polynomial operator+(const Polynomial& a, const Polynomial& b) {
    Polynomial r;
    r.degree = std::max(a.degree, b.degree);
    for (int k = 0; k <= r.degree; ++k) r.c[k] = a.c[k] + b.c[k];
    return r;
}

std::vector<double> real_roots(const Polynomial& p, double a, double b,
                               const std::function<double(double)>& evaluate) {
    Polynomial q = p;
    while (q.degree >= 0 && q.c[q.degree] == 0) --q.degree;  // drop leading zeros
    if (q.degree < 1) return {};
    if (q.degree == 1 && !evaluate) {
        // A line whose ends are of one sign has no root, which the search below would find
        // only after its allocations (a frequent case in the build's checks).
        const double fa = q(a), fb = q(b);
        if (fa != 0 && fb != 0 && (fa < 0) == (fb < 0)) return {};
    }
    const auto f = evaluate ? evaluate : std::function<double(double)>([&q](double x) { return q(x); });
    std::vector<double> breaks{a};
    if (q.degree >= 2) {
        for (double x : real_roots(q.derivative(), a, b)) breaks.push_back(x);
    }
    breaks.push_back(b);
    std::vector<double> roots;
    for (std::size_t i = 0; i + 1 < breaks.size(); ++i) {
        double lo = breaks[i], hi = breaks[i + 1];
        double flo = f(lo), fhi = f(hi);
        if (flo == 0) { roots.push_back(lo); continue; }
        if (fhi == 0 || (flo < 0) == (fhi < 0)) continue;  // a root at hi is found by the next piece
        for (int it = 0; it < 200; ++it) {
            const double mid = lo + (hi - lo) / 2;
            if (mid <= lo || mid >= hi) break;
            const double fm = f(mid);
            if (fm == 0) { lo = hi = mid; break; }
            if ((fm < 0) == (flo < 0)) { lo = mid; flo = fm; } else { hi = mid; }
        }
        roots.push_back(lo + (hi - lo) / 2);
    }
    if (f(b) == 0) roots.push_back(b);
    roots.erase(std::unique(roots.begin(), roots.end()), roots.end());
    return roots;
}

}  // namespace scriptmotion
