#include "validation/figures/silo_figures.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "validation/figures/gnuplot_figure.hpp"

namespace anomdiff::validation {

namespace {

const OrificeEvidence* find(std::span<const OrificeEvidence> evidence, double orifice) {
  for (const OrificeEvidence& e : evidence) {
    if (std::abs(e.orifice - orifice) < 1e-6) return &e;
  }
  return nullptr;
}

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

std::string label(double orifice) { return num(orifice) + " d"; }

// Log axes labelled 10^n (enhanced text: the exponent is a superscript) instead of 0.000010.
const char* const kDecadesX = "set format x \"10^{%L}\"\n";
const char* const kDecadesY = "set format y \"10^{%L}\"\n";

void add(SiloFigures& figures, const std::filesystem::path& dir, const GnuplotFigure& figure) {
  const std::string why = render(dir, figure);
  if (why.empty()) {
    figures.written.push_back(figure.name + ".png");
  } else {
    figures.not_drawn.push_back(figure.name + ".png: " + why);
  }
}

// Up to `count` window indices spread over [0, n).
std::vector<std::size_t> spread(std::size_t n, std::size_t count) {
  std::vector<std::size_t> idx;
  if (n == 0) return idx;
  if (n <= count) {
    for (std::size_t i = 0; i < n; ++i) idx.push_back(i);
    return idx;
  }
  for (std::size_t k = 0; k < count; ++k) idx.push_back(k * (n - 1) / (count - 1));
  return idx;
}

void figure1(std::span<const OrificeEvidence> evidence,
             const std::filesystem::path& dir,
             SiloFigures& figures) {
  std::vector<const OrificeEvidence*> rows;
  // The paper's two orifices in its order, then the third.
  for (double d : {11.0, 3.8, 16.0}) {
    if (const OrificeEvidence* e = find(evidence, d); e && !e->field_windows.empty()) {
      rows.push_back(e);
    }
  }
  if (rows.empty()) return;
  constexpr std::size_t kPanels = 5;
  std::ostringstream dat, gp;
  dat << "# x [d]  y [d]  v_y [d/tau], one block per (orifice, window)\n";
  long block = 0;
  // A diverging palette centred on 0: a grain at rest is white, downward flow blue.
  gp << "set multiplot layout " << rows.size() << "," << kPanels
     << " title 'Fig. 1: run-averaged vertical velocity v_y [d/tau]; time increases to the "
        "right'\n"
     << "set palette defined (-1 'blue', 0 'white', 1 'red')\nset size ratio -1\n"
     << "set xlabel 'x [d]'\nset ylabel 'y [d]'\nset xtics 10\n";
  for (const OrificeEvidence* e : rows) {
    // Symmetric about 0 (+-max|v_y| of the stationary field, the outlet's jet included), the
    // same for every window of the orifice; faster cells of a window saturate.
    double largest = 0.0;
    for (const AveragedCell& c : e->stationary_field) largest = std::max(largest, std::abs(c.vy));
    if (!(largest > 0.0)) largest = 1.0;
    gp << "set cbrange [" << num(-largest) << ":" << num(largest) << "]\n";
    for (std::size_t w : spread(e->field_windows.size(), kPanels)) {
      const FieldWindow& fw = e->field_windows[w];
      dat << "# " << label(e->orifice) << " t = " << num(fw.t_start) << "-" << num(fw.t_end)
          << "\n";
      for (const AveragedCell& c : fw.cells) {
        dat << num(c.x) << ' ' << num(c.y) << ' ' << num(c.vy) << '\n';
      }
      dat << "\n\n";
      gp << "set title '" << label(e->orifice) << ", t = " << num(fw.t_start) << "-"
         << num(fw.t_end) << " tau'\nplot 'fig1_velocity_field.dat' index " << block
         << " using 1:2:3 with points pt 5 ps 1.3 palette notitle\n";
      ++block;
    }
  }
  gp << "unset multiplot";
  add(figures, dir,
      {"fig1_velocity_field",
       300 * static_cast<int>(kPanels),
       420 * static_cast<int>(rows.size()),
       gp.str(),
       {{"fig1_velocity_field.dat", dat.str()}}});
}

void velocity_series(std::span<const OrificeEvidence> evidence,
                     const std::filesystem::path& dir,
                     SiloFigures& figures) {
  std::ostringstream dat, gp;
  dat << "# t_mid [tau]  -<v_y> [d/tau], one block per orifice\n";
  gp << "set xlabel 't since opening [tau]'\nset ylabel 'mean downward speed in the window "
        "[d/tau]'\nset key top left\nset title 'Mean velocity of the tracked grains (claim 13); "
        "arrows: t_{stat}'\n";
  std::string plot = "plot ";
  for (std::size_t i = 0; i < evidence.size(); ++i) {
    const OrificeEvidence& e = evidence[i];
    dat << "# " << label(e.orifice) << "\n";
    for (std::size_t b = 0; b < e.velocity.vy.size(); ++b) {
      dat << num(0.5 * (e.velocity.t_start[b] + e.velocity.t_end[b])) << ' '
          << num(-e.velocity.vy[b]) << '\n';
    }
    dat << "\n\n";
    gp << "set arrow " << i + 1 << " from " << num(e.t_stat.value) << ", graph 0 to "
       << num(e.t_stat.value) << ", graph 0.15 lc " << i + 1 << "\n";
    plot += std::string(i ? ", " : "") + "'fig_velocity_series.dat' index " + std::to_string(i) +
            " using 1:2 with linespoints lc " + std::to_string(i + 1) + " title '" +
            label(e.orifice) + "'";
  }
  if (evidence.empty()) return;
  add(figures, dir,
      {"fig_velocity_series", 800, 500, gp.str() + plot, {{"fig_velocity_series.dat", dat.str()}}});
}

// Figures 2, 3, 5: normalised PDFs of x (a) and z (b), semi-log.
void pdf_figure(std::span<const OrificeEvidence> evidence,
                const std::filesystem::path& dir,
                const std::string& name,
                const std::string& title,
                int which,
                SiloFigures& figures) {
  std::ostringstream dat, gp;
  dat << "# u = displacement/sd; density_x err_x density_z err_z; one block per orifice\n";
  std::vector<const OrificeEvidence*> used;
  for (const OrificeEvidence& e : evidence) {
    const PdfEvidence* p = which == 0 ? e.short_pdf : which == 1 ? e.long_pdf : e.early_pdf;
    if (!p[0].ok || !p[1].ok) continue;
    used.push_back(&e);
    dat << "# " << label(e.orifice) << ": " << p[0].count << " values, lag " << num(p[0].lag_time)
        << " tau, q_x = " << num(p[0].fit.q) << ", q_z = " << num(p[1].fit.q) << "\n";
    for (std::size_t b = 0; b < p[0].histogram.centre.size(); ++b) {
      dat << num(p[0].histogram.centre[b]) << ' ' << num(p[0].histogram.density[b]) << ' '
          << num(p[0].histogram.density_err[b]) << ' ' << num(p[1].histogram.density[b]) << ' '
          << num(p[1].histogram.density_err[b]) << '\n';
    }
    dat << "\n\n";
  }
  if (used.empty()) return;
  gp << "set multiplot layout 1,2 title '" << title << "'\nset logscale y\n"
     << kDecadesY << "set yrange [1e-5:1]\n"
     << "set xrange [-6:6]\nset xlabel 'displacement / sd'\nset ylabel 'PDF'\n"
     << "gauss(u) = exp(-u*u/2)/sqrt(2*pi)\nlaw(u) = (2/pi)/(1+u*u)**2\n";
  for (int a = 0; a < 2; ++a) {
    gp << "set title '(" << (a == 0 ? "a) horizontal x" : "b) vertical z") << "'\nplot ";
    for (std::size_t i = 0; i < used.size(); ++i) {
      gp << "'" << name << ".dat' index " << i << " using 1:" << (a == 0 ? 2 : 4) << ":"
         << (a == 0 ? 3 : 5) << " with yerrorbars pt 7 ps 0.6 title '" << label(used[i]->orifice)
         << "', ";
    }
    gp << "gauss(x) with lines dt 3 lc black title 'Gaussian'";
    if (which == 2) gp << ", law(x) with lines lc black lw 2 title '(2/pi)/(1+u^2)^2'";
    gp << "\n";
  }
  gp << "unset multiplot";
  add(figures, dir, {name, 1200, 520, gp.str(), {{name + ".dat", dat.str()}}});
}

void figure4(std::span<const OrificeEvidence> evidence,
             const std::filesystem::path& dir,
             SiloFigures& figures) {
  std::vector<const OrificeEvidence*> used;
  for (double d : {16.0, 3.8}) {
    if (const OrificeEvidence* e = find(evidence, d); e && e->stationary.ok) used.push_back(e);
  }
  if (used.empty()) return;
  std::ostringstream dat, gp;
  dat << "# mean displacement [d]  MSD_x  MSD_z [d^2]  tau [tau], one block per orifice\n";
  gp << "set multiplot layout 1," << used.size()
     << " title 'Fig. 4: stationary MSD against the mean displacement (mean flow profile "
        "removed)'\n"
     << "set logscale xy\n"
     << kDecadesX << kDecadesY << "set xlabel 'mean displacement [d]'\nset ylabel 'MSD [d^2]'\n"
     << "set key top left\n";
  for (std::size_t i = 0; i < used.size(); ++i) {
    const StationaryMsd& s = used[i]->stationary;
    dat << "# " << label(used[i]->orifice) << "\n";
    const std::size_t n = std::min(s.curve[0].msd.size(), s.curve[1].msd.size());
    for (std::size_t k = 0; k < n; ++k) {
      dat << num(s.curve[1].mean_displacement[k]) << ' ' << num(s.curve[0].msd[k]) << ' '
          << num(s.curve[1].msd[k]) << ' ' << num(s.curve[1].tau[k]) << '\n';
    }
    dat << "\n\n";
    if (n == 0) continue;
    const double x0 = s.curve[1].mean_displacement[0], y0 = s.curve[1].msd[0];
    gp << "set title '(" << static_cast<char>('a' + i) << ") " << label(used[i]->orifice)
       << "'\nplot 'fig4_msd_vs_displacement.dat' index " << i
       << " using 1:2 with points pt 6 title 'x', '' index " << i
       << " using 1:3 with points pt 8 title 'z', " << num(y0) << "*(x/" << num(x0)
       << ")**2 dt 2 lc black title 'slope 2', " << num(y0) << "*(x/" << num(x0)
       << ") dt 3 lc black title 'slope 1'\n";
  }
  gp << "unset multiplot";
  add(figures, dir,
      {"fig4_msd_vs_displacement",
       600 * static_cast<int>(used.size()),
       520,
       gp.str(),
       {{"fig4_msd_vs_displacement.dat", dat.str()}}});
}

void figure6(std::span<const OrificeEvidence> evidence,
             const std::filesystem::path& dir,
             SiloFigures& figures) {
  std::vector<const OrificeEvidence*> used;
  for (const OrificeEvidence& e : evidence) {
    if (e.early.ok && !e.early.curve[0].msd.empty()) used.push_back(&e);
  }
  if (used.empty()) return;
  std::ostringstream dat, gp;
  dat << "# t [tau]  MSD_x  MSD_z [d^2] (aging, from the opening), one block per orifice\n";
  for (const OrificeEvidence* e : used) {
    dat << "# " << label(e->orifice) << ": gamma_x = " << num(e->early.gamma[0].value)
        << ", gamma_z = " << num(e->early.gamma[1].value) << "\n";
    const std::size_t n = std::min(e->early.curve[0].msd.size(), e->early.curve[1].msd.size());
    for (std::size_t k = 0; k < n; ++k) {
      dat << num(e->early.curve[0].tau[k]) << ' ' << num(e->early.curve[0].msd[k]) << ' '
          << num(e->early.curve[1].msd[k]) << '\n';
    }
    dat << "\n\n";
  }
  const double t0 = used[0]->early.curve[0].tau.front();
  const double m0 = used[0]->early.curve[0].msd.front();
  gp << "set multiplot layout 1,2 title 'Fig. 6: MSD from the opening (early discharge)'\n"
     << "set logscale xy\n"
     << kDecadesX << kDecadesY
     << "set xlabel 't [tau]'\nset ylabel 'MSD [d^2]'\nset key top left\n";
  for (int a = 0; a < 2; ++a) {
    gp << "set title '(" << (a == 0 ? "a) horizontal" : "b) vertical") << "'\nplot ";
    for (std::size_t i = 0; i < used.size(); ++i) {
      gp << "'fig6_early_msd.dat' index " << i << " using 1:" << (a == 0 ? 2 : 3)
         << " with linespoints title '" << label(used[i]->orifice) << "', ";
    }
    gp << num(m0) << "*(x/" << num(t0) << ")**(4./3) dt 2 lc black title 't^{4/3}'\n";
  }
  gp << "unset multiplot";
  add(figures, dir, {"fig6_early_msd", 1200, 520, gp.str(), {{"fig6_early_msd.dat", dat.str()}}});
}

}  // namespace

SiloFigures write_silo_figures(std::span<const OrificeEvidence> evidence,
                               const std::filesystem::path& dir) {
  SiloFigures figures;
  std::filesystem::create_directories(dir);
  figure1(evidence, dir, figures);
  pdf_figure(evidence, dir, "fig2_pdf_short",
             "Fig. 2: stationary PDFs, mean displacement 0.1 d (normalised by sd)", 0, figures);
  pdf_figure(evidence, dir, "fig3_pdf_long",
             "Fig. 3: stationary PDFs, mean displacement 2 d (normalised by sd)", 1, figures);
  figure4(evidence, dir, figures);
  pdf_figure(evidence, dir, "fig5_pdf_early",
             "Fig. 5: PDFs from the opening to a mean displacement of 2 d", 2, figures);
  figure6(evidence, dir, figures);
  velocity_series(evidence, dir, figures);
  return figures;
}

}  // namespace anomdiff::validation
