#pragma once
// LAMMPS's public headers include "fmt/format.h" and name
// fmt::make_args_checked, as in the copy of {fmt} v7 that LAMMPS bundles
// (namespace fmt::v7_lmp). Debian's liblammps-dev ships the headers without
// that copy, and the system's {fmt} 9 no longer has make_args_checked, so the
// headers do not compile as they are. This header, first on the include path
// of the LAMMPS adapter only (lammps/CMakeLists.txt), takes the system's
// {fmt} and declares make_args_checked, so that the templates of
// LAMMPS_NS::Error and utils::logmesg parse. Their instantiations would call
// liblammps's fmt::v7_lmp symbols, which fmt 9 names differently and which
// therefore do not link: the adapter calls only the std::string overloads
// (error->all(FLERR, std::string), utils::logmesg(lmp, std::string)).
#include_next <fmt/format.h>

namespace fmt {

template <typename... Args, typename S>
auto make_args_checked(const S&, const remove_reference_t<Args>&... args) {
  return make_format_args(args...);
}

}  // namespace fmt
