#pragma once
// The paper's three operations, each defined in its own file.

#include <memory>

#include "tenon/workspace/operation.hpp"

namespace tenon::operations {

std::unique_ptr<OperationSpec> MakeFit();
std::unique_ptr<OperationSpec> MakeThread();
std::unique_ptr<OperationSpec> MakeDoubleInsert();

/// What FIT and DOUBLE-INSERT share, pair by pair (section 4.3): the
/// receiving feature is hollow, the inserted one is no thread and is no
/// larger than the receiver. `k` is 0, 1 or 2.
bool AdmitsInsertion(int k, std::span<const PairView> pairs, std::string* why);
/// A close fit: the receiver's size exceeds the insertion's by at most
/// `close_fit` of the receiver's.
bool CloseFit(const Feature& inserted, const Feature& receiver, const Tolerances& tolerances);
/// How deep a feature receives: a hollow feature's depth, else 0.
double ReceivingDepth(const Feature& receiver);
/// `%g`-style text of a number, as the planner prints it.
std::string Number(double value);

}  // namespace tenon::operations
