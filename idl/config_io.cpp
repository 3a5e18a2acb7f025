#include "idl/config_io.h"

#include <google/protobuf/descriptor.h>
#include <google/protobuf/io/coded_stream.h>
#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/reflection.h>
#include <google/protobuf/text_format.h>

#include <fstream>
#include <sstream>

namespace swarmrl::config {
namespace {

namespace gp = google::protobuf;

// Collects the parser's complaints as "source:line:column: message".
class CollectingErrors : public gp::io::ErrorCollector {
 public:
  explicit CollectingErrors(std::string source) : source_(std::move(source)) {}
  void AddError(int line, gp::io::ColumnNumber column, const std::string& message) override {
    errors_ += source_ + ":" + std::to_string(line + 1) + ":" + std::to_string(column + 1) +
               ": " + message + "\n";
  }
  void AddWarning(int line, gp::io::ColumnNumber column, const std::string& message) override {
    AddError(line, column, message);
  }
  const std::string& text() const { return errors_; }

 private:
  std::string source_;
  std::string errors_;
};

// TextFormat's static ParseFieldValueFromString logs its error through
// protobuf's logger ("[libprotobuf ERROR ...]"); a parser that records its
// errors says nothing, and the caller's message names what was expected.
bool parse_field_value(const std::string& text, const gp::FieldDescriptor* field,
                       gp::Message* message) {
  CollectingErrors errors("--set");
  gp::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  return parser.ParseFieldValueFromString(text, field, message);
}

void resolve_message(gp::Message& message) {
  const gp::Descriptor* descriptor = message.GetDescriptor();
  const gp::Reflection* reflection = message.GetReflection();
  for (int i = 0; i < descriptor->field_count(); ++i) {
    const gp::FieldDescriptor* field = descriptor->field(i);
    if (field->is_repeated()) continue;
    if (field->cpp_type() == gp::FieldDescriptor::CPPTYPE_MESSAGE) {
      resolve_message(*reflection->MutableMessage(&message, field));
      continue;
    }
    if (reflection->HasField(message, field)) continue;
    switch (field->cpp_type()) {
      case gp::FieldDescriptor::CPPTYPE_INT32:
        reflection->SetInt32(&message, field, field->default_value_int32());
        break;
      case gp::FieldDescriptor::CPPTYPE_INT64:
        reflection->SetInt64(&message, field, field->default_value_int64());
        break;
      case gp::FieldDescriptor::CPPTYPE_UINT32:
        reflection->SetUInt32(&message, field, field->default_value_uint32());
        break;
      case gp::FieldDescriptor::CPPTYPE_UINT64:
        reflection->SetUInt64(&message, field, field->default_value_uint64());
        break;
      case gp::FieldDescriptor::CPPTYPE_DOUBLE:
        reflection->SetDouble(&message, field, field->default_value_double());
        break;
      case gp::FieldDescriptor::CPPTYPE_FLOAT:
        reflection->SetFloat(&message, field, field->default_value_float());
        break;
      case gp::FieldDescriptor::CPPTYPE_BOOL:
        reflection->SetBool(&message, field, field->default_value_bool());
        break;
      case gp::FieldDescriptor::CPPTYPE_ENUM:
        reflection->SetEnum(&message, field, field->default_value_enum());
        break;
      case gp::FieldDescriptor::CPPTYPE_STRING:
        reflection->SetString(&message, field, field->default_value_string());
        break;
      case gp::FieldDescriptor::CPPTYPE_MESSAGE:
        break;
    }
  }
}

std::string field_names(const gp::Descriptor* descriptor) {
  std::string names;
  for (int i = 0; i < descriptor->field_count(); ++i) {
    if (i) names += ", ";
    names += descriptor->field(i)->name();
  }
  return names;
}

}  // namespace

pb::Config parse_config(const std::string& text, const std::string& source_name) {
  pb::Config config;
  CollectingErrors errors(source_name);
  gp::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  if (!parser.ParseFromString(text, &config)) {
    throw ConfigError("invalid config " + errors.text() +
                      "expected protobuf text format of swarmrl.pb.Config (idl/swarmrl.proto)");
  }
  return config;
}

pb::Config load_config_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("cannot read config file '" + path + "': no such readable file");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse_config(buffer.str(), path);
}

void apply_override(pb::Config& config, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError("--set '" + assignment + "': expected field=value, e.g. env.num_uavs=3");
  }
  const std::string path = assignment.substr(0, eq);
  const std::string value = assignment.substr(eq + 1);

  gp::Message* message = &config;
  std::size_t start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    const std::string name = path.substr(start, dot == std::string::npos ? dot : dot - start);
    const gp::Descriptor* descriptor = message->GetDescriptor();
    const gp::FieldDescriptor* field = descriptor->FindFieldByName(name);
    if (field == nullptr) {
      throw ConfigError("--set " + path + ": " + descriptor->full_name() + " has no field '" +
                        name + "'; expected one of: " + field_names(descriptor));
    }
    const gp::Reflection* reflection = message->GetReflection();
    if (dot != std::string::npos) {
      if (field->cpp_type() != gp::FieldDescriptor::CPPTYPE_MESSAGE || field->is_repeated()) {
        throw ConfigError("--set " + path + ": '" + name + "' is not a message, it has no fields");
      }
      message = reflection->MutableMessage(message, field);
      start = dot + 1;
      continue;
    }
    if (field->cpp_type() == gp::FieldDescriptor::CPPTYPE_MESSAGE) {
      throw ConfigError("--set " + path + ": '" + name +
                        "' is a message; name one of its fields: " +
                        field_names(field->message_type()));
    }
    if (field->is_repeated()) {
      reflection->ClearField(message, field);
      std::stringstream items(value);
      std::string item;
      while (std::getline(items, item, ',')) {
        if (item.empty()) continue;
        std::unique_ptr<gp::Message> scratch(message->New());
        if (!parse_field_value(item, field, scratch.get())) {
          throw ConfigError("--set " + path + ": '" + item + "' is not a valid " +
                            field->type_name() + " list item");
        }
        const gp::Reflection* sr = scratch->GetReflection();
        switch (field->cpp_type()) {
          case gp::FieldDescriptor::CPPTYPE_INT32:
            reflection->AddInt32(message, field, sr->GetRepeatedInt32(*scratch, field, 0));
            break;
          case gp::FieldDescriptor::CPPTYPE_DOUBLE:
            reflection->AddDouble(message, field, sr->GetRepeatedDouble(*scratch, field, 0));
            break;
          default:
            throw ConfigError("--set " + path + ": repeated " + field->type_name() +
                              " fields cannot be set from the command line");
        }
      }
      return;
    }
    if (!parse_field_value(value, field, message)) {
      std::string expected = field->type_name();
      if (field->cpp_type() == gp::FieldDescriptor::CPPTYPE_ENUM) {
        expected = "one of";
        for (int i = 0; i < field->enum_type()->value_count(); ++i) {
          expected += " " + field->enum_type()->value(i)->name();
        }
      }
      throw ConfigError("--set " + path + ": '" + value + "' is not valid; expected " + expected);
    }
    return;
  }
}

pb::Config load_config(const std::string& path, const std::vector<std::string>& overrides) {
  pb::Config config = load_config_file(path);
  for (const auto& assignment : overrides) apply_override(config, assignment);
  return config;
}

void resolve_defaults(pb::Config& config) {
  resolve_message(config);
  if (config.model().hidden_sizes_size() == 0) {
    config.mutable_model()->add_hidden_sizes(256);
    config.mutable_model()->add_hidden_sizes(256);
  }
}

std::string to_text(const pb::Config& config) {
  std::string text;
  gp::TextFormat::Printer printer;
  printer.PrintToString(config, &text);
  return text;
}

std::uint64_t config_hash(const pb::Config& config) {
  // Only what makes trajectories and weights compatible: the env and the model.
  // Transport, trainer and actor settings may differ between processes.
  pb::Config full = config;
  resolve_defaults(full);
  pb::Config resolved;
  *resolved.mutable_env() = full.env();
  *resolved.mutable_model() = full.model();
  std::string bytes;
  {
    gp::io::StringOutputStream stream(&bytes);
    gp::io::CodedOutputStream coded(&stream);
    coded.SetSerializationDeterministic(true);
    resolved.SerializeToCodedStream(&coded);
  }
  std::uint64_t hash = 1469598103934665603ULL;
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ULL;
  }
  return hash;
}

}  // namespace swarmrl::config
