// fais_dynamic_type: the generated TypeObjects, registered once, turned into DynamicTypes.
// A file of its own because the generated headers put `using namespace
// eprosima::fastrtps::types` at global scope.
#include "type_registry.hpp"

#include <fastrtps/types/TypeObjectFactory.h>

#include <mutex>

#include "fais/msg/agentTypeObject.h"
#include "fais/msg/commonTypeObject.h"
#include "fais/msg/fireTypeObject.h"
#include "fais/msg/gisTypeObject.h"
#include "fais/msg/kernelTypeObject.h"

namespace fais::spy {

eprosima::fastrtps::types::DynamicType_ptr fais_dynamic_type(const std::string& type_name) {
  // Once: registration fills the process-wide TypeObjectFactory, and doing it per sample is what
  // made -typeobject too slow for the processes themselves (idl/CMakeLists.txt).
  static std::once_flag registered;
  std::call_once(registered, [] {
    registercommonTypes();
    registergisTypes();
    registerkernelTypes();
    registeragentTypes();
    registerfireTypes();
  });
  auto* factory = eprosima::fastrtps::types::TypeObjectFactory::get_instance();
  // COMPLETE, not MINIMAL: the minimal objects carry no member names and fail to build
  // ("unsupported type kind: 241", toolchain.md section 3).
  const auto* identifier = factory->get_type_identifier(type_name, true);
  const auto* object = factory->get_type_object(type_name, true);
  if (identifier == nullptr || object == nullptr) return {};
  return factory->build_dynamic_type(type_name, identifier, object);
}

}  // namespace fais::spy
