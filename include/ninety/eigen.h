// Eigen overloads of the ninety API for meshes held as libigl users hold
// them: V an n x 3 matrix of doubles (any storage order, e.g.
// Eigen::MatrixXd), F an m x 3 matrix of integers (e.g. Eigen::MatrixXi).
// Header-only; everything goes through the flat-array API of
// <ninety/ninety.h>. Integer types wider than 32 bits are accepted as long as
// every index fits in int32 (Error otherwise).
#pragma once
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "ninety/ninety.h"

namespace ninety {
namespace detail {

template <typename DerivedV>
std::vector<double> flatten_vertices(const Eigen::MatrixBase<DerivedV>& V) {
  if (V.rows() > 0 && V.cols() != 3)
    throw Error("V must have 3 columns, it has " + std::to_string(V.cols()));
  std::vector<double> out(static_cast<std::size_t>(V.rows()) * 3);
  for (Eigen::Index i = 0; i < V.rows(); ++i)
    for (Eigen::Index j = 0; j < 3; ++j)
      out[static_cast<std::size_t>(3 * i + j)] = static_cast<double>(V(i, j));
  return out;
}

template <typename DerivedF>
std::vector<std::int32_t> flatten_faces(const Eigen::MatrixBase<DerivedF>& F) {
  if (F.rows() > 0 && F.cols() != 3)
    throw Error("F must have 3 columns (triangles), it has " + std::to_string(F.cols()));
  using Scalar = typename DerivedF::Scalar;
  static_assert(std::is_integral<Scalar>::value, "ninety: F must hold integer vertex indices");
  std::vector<std::int32_t> out(static_cast<std::size_t>(F.rows()) * 3);
  for (Eigen::Index i = 0; i < F.rows(); ++i)
    for (Eigen::Index j = 0; j < 3; ++j) {
      const Scalar value = F(i, j);
      bool negative = false;
      if constexpr (std::is_signed<Scalar>::value) negative = value < 0;
      if (negative || static_cast<unsigned long long>(value) >
                          static_cast<unsigned long long>(std::numeric_limits<std::int32_t>::max()))
        throw Error("F(" + std::to_string(i) + ", " + std::to_string(j) + ") = " +
                    std::to_string(static_cast<long long>(value)) + " is not a valid 0-based vertex index");
      out[static_cast<std::size_t>(3 * i + j)] = static_cast<std::int32_t>(value);
    }
  return out;
}

template <typename DerivedV>
void unflatten_vertices(const std::vector<double>& V, Eigen::PlainObjectBase<DerivedV>& out) {
  using Scalar = typename DerivedV::Scalar;
  const Eigen::Index n = static_cast<Eigen::Index>(V.size() / 3);
  out.resize(n, 3);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j < 3; ++j) out(i, j) = static_cast<Scalar>(V[static_cast<std::size_t>(3 * i + j)]);
}

template <typename DerivedF>
void unflatten_faces(const std::vector<std::int32_t>& F, Eigen::PlainObjectBase<DerivedF>& out) {
  using Scalar = typename DerivedF::Scalar;
  const Eigen::Index m = static_cast<Eigen::Index>(F.size() / 3);
  out.resize(m, 3);
  for (Eigen::Index i = 0; i < m; ++i)
    for (Eigen::Index j = 0; j < 3; ++j) out(i, j) = static_cast<Scalar>(F[static_cast<std::size_t>(3 * i + j)]);
}

}  // namespace detail

// Remeshes (V, F) into (V_out, F_out), resized to the result.
template <typename DerivedV, typename DerivedF, typename DerivedVO, typename DerivedFO>
Report remesh(const Eigen::MatrixBase<DerivedV>& V, const Eigen::MatrixBase<DerivedF>& F,
              Eigen::PlainObjectBase<DerivedVO>& V_out, Eigen::PlainObjectBase<DerivedFO>& F_out,
              const Options& options = {}) {
  const std::vector<double> v = detail::flatten_vertices(V);
  const std::vector<std::int32_t> f = detail::flatten_faces(F);
  std::vector<double> vo;
  std::vector<std::int32_t> fo;
  Report report = remesh(v, f, vo, fo, options);
  detail::unflatten_vertices(vo, V_out);
  detail::unflatten_faces(fo, F_out);
  return report;
}

// In place: V and F are replaced by the result.
template <typename DerivedV, typename DerivedF>
Report remesh(Eigen::PlainObjectBase<DerivedV>& V, Eigen::PlainObjectBase<DerivedF>& F, const Options& options = {}) {
  std::vector<double> v = detail::flatten_vertices(V);
  std::vector<std::int32_t> f = detail::flatten_faces(F);
  Report report = remesh(v, f, options);
  detail::unflatten_vertices(v, V);
  detail::unflatten_faces(f, F);
  return report;
}

template <typename DerivedV, typename DerivedF>
Stats stats(const Eigen::MatrixBase<DerivedV>& V, const Eigen::MatrixBase<DerivedF>& F, double max_angle = 90.0) {
  return stats(detail::flatten_vertices(V), detail::flatten_faces(F), max_angle);
}

template <typename DerivedV, typename DerivedF>
void validate(const Eigen::MatrixBase<DerivedV>& V, const Eigen::MatrixBase<DerivedF>& F) {
  validate(detail::flatten_vertices(V), detail::flatten_faces(F));
}

}  // namespace ninety
