#include "dense6.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace stewart::detail {

bool Lu6::factor(const Matrix6& A) {
#pragma GCC unroll 6
    for (int i = 0; i < 6; ++i)
#pragma GCC unroll 6
        for (int j = 0; j < 6; ++j)
            m_[i][j] = A(i, j);
    sign_ = 1.0;
#pragma GCC unroll 6
    for (int k = 0; k < 6; ++k) {
        int p = k;
        double best = std::abs(m_[k][k]);
#pragma GCC unroll 6
        for (int i = k + 1; i < 6; ++i)
            if (std::abs(m_[i][k]) > best)
                best = std::abs(m_[i][k]), p = i;
        if (!(best > 0.0)) // zero or NaN pivot
            return false;
        if (p != k) {
            std::swap(m_[p], m_[k]);
            sign_ = -sign_;
        }
        const double inv = 1.0 / m_[k][k];
#pragma GCC unroll 6
        for (int i = k + 1; i < 6; ++i) {
            const double l = m_[i][k] * inv;
            m_[i][k] = l;
#pragma GCC unroll 6
            for (int j = k + 1; j < 6; ++j)
                m_[i][j] -= l * m_[k][j];
        }
    }
    return true;
}

double Lu6::determinant() const {
    double d = sign_;
#pragma GCC unroll 6
    for (int k = 0; k < 6; ++k)
        d *= m_[k][k];
    return d;
}

double Lu6::inverseFrobeniusNorm() const {
    // L⁻¹ (unit lower triangular), column by column.
    double li[6][6]{};
#pragma GCC unroll 6
    for (int j = 0; j < 6; ++j) {
        li[j][j] = 1.0;
#pragma GCC unroll 6
        for (int i = j + 1; i < 6; ++i) {
            double s = 0.0;
#pragma GCC unroll 6
            for (int k = j; k < i; ++k)
                s -= m_[i][k] * li[k][j];
            li[i][j] = s;
        }
    }
    // U⁻¹ (upper triangular), row by row from the bottom.
    double ui[6][6]{};
#pragma GCC unroll 6
    for (int i = 5; i >= 0; --i) {
        const double inv = 1.0 / m_[i][i];
        ui[i][i] = inv;
#pragma GCC unroll 6
        for (int j = i + 1; j < 6; ++j) {
            double s = 0.0;
#pragma GCC unroll 6
            for (int k = i + 1; k <= j; ++k)
                s += m_[i][k] * ui[k][j];
            ui[i][j] = -s * inv;
        }
    }
    // ‖U⁻¹ L⁻¹‖_F²; entry (i, j) sums k from max(i, j) to 5.
    double sum = 0.0;
#pragma GCC unroll 6
    for (int i = 0; i < 6; ++i)
#pragma GCC unroll 6
        for (int j = 0; j < 6; ++j) {
            double x = 0.0;
#pragma GCC unroll 6
            for (int k = std::max(i, j); k < 6; ++k)
                x += ui[i][k] * li[k][j];
            sum += x * x;
        }
    return std::sqrt(sum);
}

bool symmetricEigenvalues(const Matrix6& A, Vector6& eigenvalues) {
    constexpr int n = 6;
    double a[n][n];
#pragma GCC unroll 6
    for (int i = 0; i < n; ++i)
#pragma GCC unroll 6
        for (int j = 0; j < n; ++j)
            a[i][j] = A(i, j);
    double d[n], e[n];

// Householder: for each column k, reflect a[k+1.., k] onto a multiple of the first unit vector.
#pragma GCC unroll 6
    for (int k = 0; k < n - 2; ++k) {
        double norm2 = 0.0;
#pragma GCC unroll 6
        for (int i = k + 1; i < n; ++i)
            norm2 += a[i][k] * a[i][k];
        const double x0 = a[k + 1][k];
        const double alpha = x0 >= 0.0 ? -std::sqrt(norm2) : std::sqrt(norm2);
        double v[n] = {};
        double vnorm2 = 0.0;
#pragma GCC unroll 6
        for (int i = k + 1; i < n; ++i) {
            v[i] = a[i][k] - (i == k + 1 ? alpha : 0.0);
            vnorm2 += v[i] * v[i];
        }
        e[k] = alpha;
        d[k] = a[k][k];
        if (vnorm2 == 0.0) {
            e[k] = x0;
            continue;
        }
        const double scale = 1.0 / std::sqrt(vnorm2);
#pragma GCC unroll 6
        for (int i = k + 1; i < n; ++i)
            v[i] *= scale;
        // Trailing block B ← H B H with H = I − 2 v vᵀ: p = B v, q = p − (vᵀp) v, B ← B − 2 (v qᵀ + q vᵀ).
        double p[n] = {};
        double vp = 0.0;
#pragma GCC unroll 6
        for (int i = k + 1; i < n; ++i) {
#pragma GCC unroll 6
            for (int j = k + 1; j < n; ++j)
                p[i] += a[i][j] * v[j];
            vp += v[i] * p[i];
        }
#pragma GCC unroll 6
        for (int i = k + 1; i < n; ++i)
            p[i] -= vp * v[i];
#pragma GCC unroll 6
        for (int i = k + 1; i < n; ++i)
#pragma GCC unroll 6
            for (int j = k + 1; j < n; ++j)
                a[i][j] -= 2.0 * (v[i] * p[j] + p[i] * v[j]);
    }
    d[n - 2] = a[n - 2][n - 2];
    d[n - 1] = a[n - 1][n - 1];
    e[n - 2] = a[n - 1][n - 2];
    e[n - 1] = 0.0;

    // Implicit QL on the tridiagonal (d, e): deflate from the top, one eigenvalue at a time.
    constexpr double eps = std::numeric_limits<double>::epsilon();
    for (int l = 0; l < n; ++l) {
        for (int iteration = 0;; ++iteration) {
            int m = l;
            for (; m < n - 1; ++m)
                if (std::abs(e[m]) <= eps * (std::abs(d[m]) + std::abs(d[m + 1])))
                    break;
            if (m == l)
                break;
            if (iteration == 60)
                return false;
            // Shift: the eigenvalue of the leading 2×2 block closer to d[l].
            double g = (d[l + 1] - d[l]) / (2.0 * e[l]);
            double r = std::sqrt(g * g + 1.0);
            g = d[m] - d[l] + e[l] / (g + std::copysign(r, g));
            double s = 1.0, c = 1.0, p = 0.0;
            int i = m - 1;
            bool deflated = false;
            for (; i >= l; --i) {
                const double f = s * e[i];
                const double b = c * e[i];
                r = std::sqrt(f * f + g * g);
                e[i + 1] = r;
                if (r == 0.0) { // underflow: the block splits here
                    d[i + 1] -= p;
                    e[m] = 0.0;
                    deflated = true;
                    break;
                }
                s = f / r;
                c = g / r;
                g = d[i + 1] - p;
                r = (d[i] - g) * s + 2.0 * c * b;
                p = s * r;
                d[i + 1] = g + p;
                g = c * r - b;
            }
            if (deflated)
                continue;
            d[l] -= p;
            e[l] = g;
            e[m] = 0.0;
        }
    }
    std::sort(d, d + n);
    for (int i = 0; i < n; ++i)
        eigenvalues[i] = d[i];
    return true;
}

} // namespace stewart::detail
