#pragma once
// The wire types of FAIS as DynamicTypes, built from TypeObjects generated for the spy alone
// (tools/spy/CMakeLists.txt: fastddsgen -typeobject), never fetched over the wire.

#include <fastrtps/types/DynamicTypePtr.h>

#include <string>

namespace fais::spy {

/// The DynamicType of the FAIS wire type `type_name` ("fais::msg::Score"), from its COMPLETE
/// TypeObject; null when `type_name` is not a type of idl/*.idl. Thread-safe.
eprosima::fastrtps::types::DynamicType_ptr fais_dynamic_type(const std::string& type_name);

}  // namespace fais::spy
