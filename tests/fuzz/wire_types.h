// SPDX-License-Identifier: Apache-2.0
#pragma once

// The wire types as the Fast DDS transport pairs them (common/dds/igmpc/dds/wire_types.h), under
// the names the fuzz targets use.

#include "igmpc/dds/wire_types.h"

namespace igmpc::fuzz {

template <typename SampleType>
using WireType = dds::Wire<SampleType>;
using dds::withSampleType;

}  // namespace igmpc::fuzz
