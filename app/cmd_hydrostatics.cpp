// propwave hydrostatics HULL --draft T: volume, centres, waterplane, metacentres, coefficients.
#include <cmath>
#include <iostream>
#include <memory>

#include "commands.hpp"
#include "propwave/core/error.hpp"
#include "propwave/io/hull_io.hpp"
#include "propwave/io/result_table.hpp"

namespace propwave::app {

Action add_hydrostatics(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "hydrostatics",
      "Hydrostatics of a hull at a draft and trim: volume, LCB, KB, waterplane area, LCF, BM_T,\n"
      "BM_L, C_B, C_M, C_WP, C_P. HULL is NMRI offsets (.fix), a station CSV (x,y,z) or a closed\n"
      "surface (.obj, .stl). Lengths in the hull file's units times --scale; x from the AP,\n"
      "z above the base line; LCB in % Lpp from midship, + forward.");
  struct Opts {
    std::string file, format = "table";
    double draft = 0, trim = 0, lpp = 0, scale = 1;
    io::MeshFrame mesh;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("hull", o->file, "Hull file (.fix, .csv, .obj, .stl)")->required();
  cmd->add_option("--draft", o->draft, "Mean draft at midship, in the output units (after --scale)")->required();
  cmd->add_option("--trim", o->trim, "Trim T_aft - T_fwd (+ by the stern), output units")->check(finite_number())->capture_default_str();
  cmd->add_option("--lpp", o->lpp, "Lpp in the hull file's units (required: the hull files do not carry it)");
  cmd->add_option("--scale", o->scale, "Multiply every hull length by this (e.g. 1/31.6 for model scale)")
      ->capture_default_str();
  cmd->add_option("--x-ap", o->mesh.x_ap, "Meshes: x of the AP in mesh units")->check(finite_number())->capture_default_str();
  cmd->add_option("--z-base", o->mesh.z_base, "Meshes: z of the base line in mesh units")->check(finite_number())->capture_default_str();
  cmd->add_option("--stations", o->mesh.stations, "Meshes: stations to cut, 5 to 400 (as the case file's hull.stations)")
      ->check(CLI::Range(5, 400))
      ->capture_default_str();
  cmd->add_flag("--bow-minus-x", o->mesh.bow_towards_minus_x, "Meshes: the bow points towards -x");
  add_format_option(*cmd, o->format);
  return [o] {
    const auto format = io::parse_output_format(o->format);
    if (!(o->scale > 0) || !std::isfinite(o->scale)) throw InputError("command line", "--scale", std::to_string(o->scale), "a positive factor");
    const double lpp = o->lpp;
    const std::filesystem::path path = o->file;
    io::check_hull_file(path);  // a case file or a typo is named before the missing --lpp
    if (lpp == 0)
      throw InputError("command line", "--lpp", "missing", "the hull's Lpp in the file's units (the hull files do not carry it)");
    if (!(lpp > 0) || !std::isfinite(lpp))
      throw InputError("command line", "--lpp", std::to_string(lpp), "a positive, finite Lpp in the file's units");
    o->mesh.lpp = lpp;
    const Hull hull = scaled(io::read_hull(path, lpp, o->mesh), o->scale);
    const Hydrostatics h = hydrostatics(hull, o->draft, o->trim);
    io::ResultTable t;
    t.columns = {"draft_m", "trim_m", "volume_m3", "lcb_from_ap_m", "lcb_pct_from_midship", "kb_m",
                 "awp_m2", "lcf_from_ap_m", "bmt_m", "bml_m", "beam_wl_m", "midship_area_m2",
                 "cb", "cm", "cwp", "cp"};
    t.add({h.draft_m, h.trim_m, h.volume_m3, h.lcb_from_ap_m, h.lcb_from_midship_pct, h.kb_m,
           h.waterplane_area_m2, h.lcf_from_ap_m, h.bmt_m, h.bml_m, h.beam_wl_m, h.midship_area_m2,
           h.cb, h.cm, h.cwp, h.cp});
    std::cout << io::render(t, format);
    return 0;
  };
}

}  // namespace propwave::app
