#pragma once
// A sample of any type as JSON, walking Fast DDS 2.9 DynamicData by its DynamicType. Fast DDS's
// own DynamicDataHelper::print throws on enums and prints text, not data (toolchain.md 9c).

#include <fastrtps/types/DynamicData.h>
#include <fastrtps/types/DynamicTypePtr.h>

#include <nlohmann/json.hpp>

namespace fais::spy {

/// `data` (a struct of type `type`) as a JSON object in IDL member order: members by their IDL
/// names, enums as their enumerator names, structs as objects, sequences and arrays as arrays,
/// octets and integers as numbers, strings as strings. Typedefs are looked through.
/// Throws fais::Error for a kind FAIS's IDL does not use (unions, maps, bitmasks) or a member
/// that cannot be read.
nlohmann::ordered_json to_json(eprosima::fastrtps::types::DynamicData& data,
                               const eprosima::fastrtps::types::DynamicType_ptr& type);

}  // namespace fais::spy
