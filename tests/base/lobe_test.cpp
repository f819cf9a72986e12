// The BSDF lobes (materials/lambert_lobe.h, phong_lobe.h) against their own definitions:
//  - sample() draws directions with the density pdf() states: a chi² test of the sampled
//    directions against pdf integrated over bins (Nori's test), with the directions a lobe
//    rejects (below the surface) as one more bin;
//  - f·cos/pdf over sampled directions averages to the directional albedo the headers state
//    (kd for Lambert, exactly ks for Phong at normal incidence);
//  - scale()·polygonIntegral() equals the quadrature of f·cos over a quad light, so the closed
//    form the ratio estimator uses describes the same lobe as f.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "materials/lambert_lobe.h"
#include "materials/phong_lobe.h"
#include "math/frame.h"
#include "math/hash.h"

namespace penumbra {
namespace {

const Vec3 kNormal(0, 0, 1);

Vec3 incidence(float degrees) {
    const float t = float(degrees * M_PI / 180);
    return {std::sin(t), 0, std::cos(t)};
}

struct Case {
    std::string name;
    std::function<const Lobe&()> lobe;
    Vec3 wo;
};

// The upper 1e-7 quantile of χ² with k degrees of freedom (Wilson–Hilferty; z = 5.2).
double chiSquareThreshold(int k) {
    const double z = 5.2, a = 2.0 / (9.0 * k);
    return k * std::pow(1 - a + z * std::sqrt(a), 3);
}

// χ² of n samples against pdf over nCos × nPhi bins of (cos θ, φ) about the z axis, bins
// with fewer than 5 expected samples pooled, plus the bin of rejected samples.
void expectSamplesFollowPdf(const Lobe& lobe, const Vec3& wo, const std::string& name) {
    const int nCos = 32, nPhi = 32, subCos = 64, subPhi = 8, n = 1000000;
    std::vector<double> observed(nCos * nPhi + 1, 0), expected(nCos * nPhi + 1, 0);
    for (int i = 0; i < n; ++i) {
        SampleStream rng(hashWords(0x10be, uint64_t(i)));
        const float u1 = rng.next(), u2 = rng.next();
        Vec3 wi;
        if (!lobe.sample(wo, u1, u2, wi)) {
            ++observed.back();
            continue;
        }
        const double cosTheta = std::clamp(double(wi.z), -1.0, 1.0);
        double phi = std::atan2(double(wi.y), double(wi.x));
        if (phi < 0) phi += 2 * M_PI;
        const int c = std::min(nCos - 1, int((cosTheta + 1) / 2 * nCos));
        const int p = std::min(nPhi - 1, int(phi / (2 * M_PI) * nPhi));
        ++observed[size_t(c * nPhi + p)];
    }
    double accepted = 0;
    for (int c = 0; c < nCos; ++c)
        for (int p = 0; p < nPhi; ++p) {
            // Simpson's rule in cos θ (a narrow lobe peaks there; the rejected bin's expectation
            // is one minus all the others, so their quadrature must be tight), midpoint in φ.
            double integral = 0;
            for (int i = 0; i <= subCos; ++i)
                for (int j = 0; j < subPhi; ++j) {
                    const double cosTheta = -1 + 2 * (c + double(i) / subCos) / nCos;
                    const double phi = 2 * M_PI * (p + (j + 0.5) / subPhi) / nPhi;
                    const double s = std::sqrt(std::max(0.0, 1 - cosTheta * cosTheta));
                    const Vec3 wi(float(s * std::cos(phi)), float(s * std::sin(phi)), float(cosTheta));
                    const double weight = i == 0 || i == subCos ? 1 : (i % 2 ? 4 : 2);
                    integral += weight * lobe.pdf(wo, wi);
                }
            integral *= (2.0 / nCos) / (3 * subCos) * (2 * M_PI / nPhi) / subPhi;
            expected[size_t(c * nPhi + p)] = integral * n;
            accepted += integral;
        }
    expected.back() = std::max(0.0, 1 - accepted) * n;
    double chi2 = 0, pooledObserved = 0, pooledExpected = 0;
    int bins = 0;
    for (size_t b = 0; b < expected.size(); ++b) {
        if (expected[b] < 5) {
            pooledObserved += observed[b];
            pooledExpected += expected[b];
            continue;
        }
        chi2 += (observed[b] - expected[b]) * (observed[b] - expected[b]) / expected[b];
        ++bins;
    }
    if (pooledExpected >= 5) {
        chi2 += (pooledObserved - pooledExpected) * (pooledObserved - pooledExpected) / pooledExpected;
        ++bins;
    } else {
        EXPECT_LT(pooledObserved, 25) << name << ": samples where the pdf says there are almost none";
    }
    EXPECT_LT(chi2, chiSquareThreshold(bins - 1)) << name << ": " << bins << " bins";
}

// Mean and standard error of f·cos/pdf (green channel) over n sampled directions.
void expectAlbedo(const Lobe& lobe, const Vec3& wo, double albedo, const std::string& name) {
    const int n = 400000;
    double sum = 0, sum2 = 0;
    for (int i = 0; i < n; ++i) {
        SampleStream rng(hashWords(0xa1be, uint64_t(i)));
        const float u1 = rng.next(), u2 = rng.next();
        Vec3 wi;
        double x = 0;
        if (lobe.sample(wo, u1, u2, wi)) x = lobe.f(wo, wi).g * dot(kNormal, wi) / lobe.pdf(wo, wi);
        sum += x;
        sum2 += x * x;
    }
    const double mean = sum / n, error = std::sqrt(std::max(0.0, sum2 / n - mean * mean) / n);
    EXPECT_NEAR(mean, albedo, 5 * error + 1e-6) << name;
}

const LambertLobe kLambert(Color(0.3f, 0.6f, 0.9f), kNormal);

TEST(Lobe, SamplesFollowTheirPdf) {
    for (float degrees : {0.0f, 60.0f}) {
        const Vec3 wo = incidence(degrees);
        expectSamplesFollowPdf(kLambert, wo, "lambert at " + std::to_string(degrees));
        for (float e : {1.0f, 10.0f, 100.0f}) {
            const PhongLobe phong(Color(0.5f), e, kNormal, wo);
            expectSamplesFollowPdf(phong, wo, "phong e=" + std::to_string(e) + " at " + std::to_string(degrees));
        }
    }
}

TEST(Lobe, SampledEstimateGivesTheDirectionalAlbedo) {
    expectAlbedo(kLambert, incidence(0), 0.6, "lambert, normal incidence");
    expectAlbedo(kLambert, incidence(70), 0.6, "lambert, 70 degrees");
    // Normal incidence: the normalised Phong lobe reflects exactly ks, for every exponent.
    for (float e : {1.0f, 10.0f, 100.0f, 1000.0f})
        expectAlbedo(PhongLobe(Color(0.5f), e, kNormal, incidence(0)), incidence(0), 0.5, "phong e=" + std::to_string(e));
}

// ∫ f(wo, ω)·cos θ dω over the parallelogram corner + s·eu + t·ev seen from the origin, by
// the midpoint rule in (s, t): dω = cos θ_light / r² dA.
double quadrature(const Lobe& lobe, const Vec3& wo, const Vec3d& corner, const Vec3d& eu, const Vec3d& ev) {
    const int n = 600;
    const Vec3d nLight = normalize(cross(eu, ev));
    const double area = length(cross(eu, ev));
    double sum = 0;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
            const Vec3d q = corner + eu * ((i + 0.5) / n) + ev * ((j + 0.5) / n);
            const double r2 = dot(q, q);
            const Vec3d w = q / std::sqrt(r2);
            sum += lobe.f(wo, Vec3(w)).g * std::max(0.0, w.z) * std::abs(dot(w, nLight)) / r2;
        }
    return sum * area / (double(n) * n);
}

TEST(Lobe, ClosedFormIsTheIntegralOfF) {
    const Vec3d corner(-0.7, 0.2, 1.5), eu(1.2, 0, 0), ev(0, 0.9, 0.3);
    const Vec3d polygon[4] = {corner, corner + eu, corner + eu + ev, corner + ev};
    for (float degrees : {0.0f, 30.0f}) {
        const Vec3 wo = incidence(degrees);
        const LambertLobe lambert(Color(0.6f), kNormal);
        const PhongLobe phong(Color(0.5f), 12, kNormal, wo);
        for (const Lobe* lobe : {static_cast<const Lobe*>(&lambert), static_cast<const Lobe*>(&phong)}) {
            double integral = 0;
            ASSERT_TRUE(lobe->polygonIntegral(Vec3(0, 0, 0), polygon, 4, integral));
            const double closed = lobe->scale().g * integral;
            EXPECT_NEAR(closed, quadrature(*lobe, wo, corner, eu, ev), 2e-4 * closed) << degrees;
        }
    }
    // No closed form for exponents the recurrence does not take.
    double integral;
    EXPECT_FALSE(PhongLobe(Color(0.5f), 12.5f, kNormal, incidence(0)).polygonIntegral(Vec3(), polygon, 4, integral));
    EXPECT_FALSE(PhongLobe(Color(0.5f), 2000, kNormal, incidence(0)).polygonIntegral(Vec3(), polygon, 4, integral));
}

}  // namespace
}  // namespace penumbra
