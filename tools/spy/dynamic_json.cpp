// to_json: DynamicData -> JSON, by type kind.
#include "dynamic_json.hpp"

#include <fastrtps/types/DynamicType.h>
#include <fastrtps/types/DynamicTypeMember.h>
#include <fastrtps/types/MemberDescriptor.h>
#include <fastrtps/types/TypeDescriptor.h>

#include <map>
#include <string>

#include "fais/core/error.hpp"

namespace fais::spy {

namespace types = eprosima::fastrtps::types;
using Json = nlohmann::ordered_json;
using types::DynamicData;
using types::DynamicType_ptr;
using types::MemberId;
using types::ReturnCode_t;

namespace {

/// A typedef (EntityId) is a DynamicType of kind TK_ALIAS whose data is the base type's.
DynamicType_ptr resolved(DynamicType_ptr type) {
  while (type && type->get_kind() == types::TK_ALIAS) type = type->get_descriptor()->get_base_type();
  return type;
}

void check(ReturnCode_t rc, const std::string& what) {
  if (rc != ReturnCode_t::RETCODE_OK) throw Error("cannot read " + what + " of a sample (DynamicData)");
}

std::string utf8_of(const std::wstring& text) {
  std::string out;
  for (wchar_t wc : text) {
    const auto c = static_cast<std::uint32_t>(wc);
    if (c < 0x80) {
      out += static_cast<char>(c);
    } else if (c < 0x800) {
      out += static_cast<char>(0xc0 | (c >> 6));
      out += static_cast<char>(0x80 | (c & 0x3f));
    } else if (c < 0x10000) {
      out += static_cast<char>(0xe0 | (c >> 12));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3f));
      out += static_cast<char>(0x80 | (c & 0x3f));
    } else {
      out += static_cast<char>(0xf0 | (c >> 18));
      out += static_cast<char>(0x80 | ((c >> 12) & 0x3f));
      out += static_cast<char>(0x80 | ((c >> 6) & 0x3f));
      out += static_cast<char>(0x80 | (c & 0x3f));
    }
  }
  return out;
}

Json struct_json(DynamicData& data, const DynamicType_ptr& type, const std::string& path);

/// Reads one value of `owner`: member `id` of a struct, or element `id` of a collection.
template <class T>
T get(DynamicData& owner, MemberId id, ReturnCode_t (DynamicData::*getter)(T&, MemberId) const, const std::string& path) {
  T value{};
  check((owner.*getter)(value, id), path);
  return value;
}

/// Something to loan and hand back, so an exception cannot leak the loan.
class Loan {
public:
  Loan(DynamicData& owner, MemberId id, const std::string& path) : owner_(owner), data_(owner.loan_value(id)) {
    if (data_ == nullptr) throw Error("cannot read " + path + " of a sample (DynamicData loan)");
  }
  ~Loan() { owner_.return_loaned_value(data_); }
  Loan(const Loan&) = delete;
  Loan& operator=(const Loan&) = delete;
  DynamicData& operator*() const { return *data_; }

private:
  DynamicData& owner_;
  DynamicData* data_;
};

/// The value `id` of `owner`, whose type is `declared`.
Json value_json(DynamicData& owner, MemberId id, const DynamicType_ptr& declared, const std::string& path) {
  const DynamicType_ptr type = resolved(declared);
  if (!type) throw Error(path + ": no type");
  switch (type->get_kind()) {
    case types::TK_BOOLEAN: return get<bool>(owner, id, &DynamicData::get_bool_value, path);
    case types::TK_BYTE: return get<types::octet>(owner, id, &DynamicData::get_byte_value, path);
    case types::TK_INT16: return get<std::int16_t>(owner, id, &DynamicData::get_int16_value, path);
    case types::TK_INT32: return get<std::int32_t>(owner, id, &DynamicData::get_int32_value, path);
    case types::TK_INT64: return get<std::int64_t>(owner, id, &DynamicData::get_int64_value, path);
    case types::TK_UINT16: return get<std::uint16_t>(owner, id, &DynamicData::get_uint16_value, path);
    case types::TK_UINT32: return get<std::uint32_t>(owner, id, &DynamicData::get_uint32_value, path);
    case types::TK_UINT64: return get<std::uint64_t>(owner, id, &DynamicData::get_uint64_value, path);
    case types::TK_FLOAT32: return get<float>(owner, id, &DynamicData::get_float32_value, path);
    case types::TK_FLOAT64: return get<double>(owner, id, &DynamicData::get_float64_value, path);
    case types::TK_FLOAT128:
      return static_cast<double>(get<long double>(owner, id, &DynamicData::get_float128_value, path));
    case types::TK_CHAR8: return std::string(1, get<char>(owner, id, &DynamicData::get_char8_value, path));
    case types::TK_CHAR16: return utf8_of(std::wstring(1, get<wchar_t>(owner, id, &DynamicData::get_char16_value, path)));
    case types::TK_STRING8: return get<std::string>(owner, id, &DynamicData::get_string_value, path);
    case types::TK_STRING16: return utf8_of(get<std::wstring>(owner, id, &DynamicData::get_wstring_value, path));
    case types::TK_ENUM: {
      // By name: the enumerator is what a reader of the IDL knows, its ordinal is not.
      std::string name;
      check(owner.get_enum_value(name, id), path);
      return name;
    }
    case types::TK_STRUCTURE: {
      const Loan member(owner, id, path);
      return struct_json(*member, type, path);
    }
    case types::TK_SEQUENCE:
    case types::TK_ARRAY: {
      const Loan collection(owner, id, path);
      const DynamicType_ptr element = type->get_descriptor()->get_element_type();
      Json out = Json::array();
      const std::uint32_t n = (*collection).get_item_count();
      // Elements are keyed by their index (get_member_id_at_index only knows struct members);
      // a multi-dimensional array is walked flat, in row-major order.
      for (std::uint32_t i = 0; i < n; ++i) {
        out.push_back(value_json(*collection, static_cast<MemberId>(i), element, path + "[" + std::to_string(i) + "]"));
      }
      return out;
    }
    default:
      throw Error(path + ": type kind " + std::to_string(type->get_kind()) + " (" + type->get_name() +
                  ") is not one FAIS's IDL uses; the spy cannot print it");
  }
}

Json struct_json(DynamicData& data, const DynamicType_ptr& type, const std::string& path) {
  std::map<MemberId, types::DynamicTypeMember*> members;  // by id: IDL declaration order
  check(type->get_all_members(members), path.empty() ? type->get_name() : path);
  Json out = Json::object();
  for (const auto& [id, member] : members) {
    const std::string name = member->get_name();
    const std::string at = path.empty() ? name : path + "." + name;
    out[name] = value_json(data, id, member->get_descriptor()->get_type(), at);
  }
  return out;
}

}  // namespace

Json to_json(DynamicData& data, const DynamicType_ptr& type) {
  const DynamicType_ptr t = resolved(type);
  if (!t || t->get_kind() != types::TK_STRUCTURE) throw Error("only struct samples can be printed");
  return struct_json(data, t, "");
}

}  // namespace fais::spy
