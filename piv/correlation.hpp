#pragma once
// Cross-correlation of an interrogation area with its search window by FFT (FFTW 3): the area a
// (n × n, minus its mean, zero-padded to 2n × 2n) against the window b of the second image
// (2n × 2n centred on the area, minus its mean), R(s) = Σ_{x∈a} a(x) b(x + s) =
// F⁻¹[conj(F a) · F b](s); the displacement s_p of the particle images is the location of the
// highest normalised correlation R(s)/√(Σa² Σ_{x∈a}(b(x+s) − b̄(s))²), b̄(s) the mean of b under
// the shifted area, with |s| ≤ n/2 (Westerweel 1997, Meas. Sci. Technol. 8, 1379; Deen et al. 2006, Chem.
// Eng. Sci. 62, 28-44, eq. 9 for the shape of the peak). The larger window keeps every pair of
// particle images up to that displacement: correlating two n × n areas instead weights R by the
// overlap (1 − |s|/n), which pulls the peak of the broad correlation of particle images of many
// pixels towards zero by about σ²/n (σ the peak width), half a pixel here.
// Around the highest sample R is evaluated again on a grid of 0.1 px within ±1 px (the inverse
// DFT of the cross spectrum at those points, the upsampled DFT of Guizar-Sicairos, Thurman &
// Fienup 2008, Opt. Lett. 33, 156), and the peak of that grid is located with the three-point
// Gaussian fit along each axis,
//   δ = (ln R₋ − ln R₊) / (2 (ln R₋ − 2 ln R₀ + ln R₊)),
// exact for a Gaussian peak (Willert & Gharib 1991, Exp. Fluids 10, 181; the three-point parabola
// where a neighbour is not positive).
#include <complex>
#include <vector>

namespace mlf::piv {

struct Peak {
    double dx = 0.0, dz = 0.0;  // displacement of b relative to a [px], columns and rows
    double height = 0.0;        // normalised correlation at the peak: 1 for identical patterns
    bool valid = false;         // false when an area is uniform (nothing to correlate)
};

class Correlator {
public:
    explicit Correlator(int n);  // areas of n × n pixels
    ~Correlator();
    Correlator(const Correlator&) = delete;
    Correlator& operator=(const Correlator&) = delete;

    int size() const { return n_; }
    // a: n × n, b: 2n × 2n with the area at its centre (offset n/2), both row-major [row][column].
    Peak correlate(const std::vector<double>& a, const std::vector<double>& b);

private:
    int n_, big_;
    double* real_ = nullptr;  // n × n
    void* spec_a_ = nullptr;  // fftw_complex n × (n/2 + 1)
    void* spec_b_ = nullptr;
    void* forward_a_ = nullptr;  // fftw_plan
    void* forward_b_ = nullptr;
    void* backward_ = nullptr;
    double* in_b_ = nullptr;
    void fine_grid(const std::vector<std::complex<double>>& spec, int bi, int bj, std::vector<double>& out);
    std::vector<double> corr_, s1_, s2_, fine_, fine_s1_, fine_s2_;
    std::vector<std::complex<double>> cross_, cross_s1_, cross_s2_, box_, spec_a_copy_, t_, phase_x_, phase_z_,
        shift_x_, shift_z_;
    static constexpr int kUpsample = 10;
};

// Sub-pixel offset of a peak from its samples at −1, 0, +1 (Gaussian, else parabola), in (−½, ½).
double subpixel_offset(double minus, double centre, double plus);

}  // namespace mlf::piv
