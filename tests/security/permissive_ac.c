// Test tool: the access-control plugin of an attacker's modified middleware. It is Cyclone's
// stock plugin (libdds_security_ac, loaded from TCF_STOCK_AC_LIBRARY) with the checks of the
// participant's OWN entities turned into "allowed": an identity whose permissions grant it
// nothing still creates its topics, writers and readers. Every other function (permissions
// validation, tokens, security attributes, and the checks of REMOTE entities) is the stock
// one, so the peers' access control is what must refuse it (secure_mission_test).
//
// Cyclone loads it through Security/AccessControl/Library with
//   initFunction="init_permissive_access_control"
//   finalizeFunction="finalize_permissive_access_control"
// Each local check the stock plugin refused is logged to stderr ("permissive_ac: allowed ...").
#include <dlfcn.h>
#include <stdio.h>

#include "dds/security/core/dds_security_utils.h"
#include "dds/security/dds_security_api.h"

#ifndef TCF_STOCK_AC_LIBRARY
#error "TCF_STOCK_AC_LIBRARY (path of Cyclone's libdds_security_ac.so) must be defined"
#endif

// The stock functions replaced in the table; every instance of the stock plugin has the same.
static DDS_Security_access_control_check_create_participant stock_create_participant;
static DDS_Security_access_control_check_create_topic stock_create_topic;
static DDS_Security_access_control_check_create_datawriter stock_create_datawriter;
static DDS_Security_access_control_check_create_datareader stock_create_datareader;
static DDS_Security_access_control_check_local_datawriter_register_instance stock_register;
static DDS_Security_access_control_check_local_datawriter_dispose_instance stock_dispose;

// What the stock plugin said, logged when it refused; the answer is always "allowed".
static DDS_Security_boolean allowed(const char* check, const char* what, DDS_Security_boolean stock,
                                    DDS_Security_SecurityException* ex) {
  if (!stock) {
    fprintf(stderr, "permissive_ac: allowed %s %s (the stock plugin refused: %s)\n", check, what,
            ex->message ? ex->message : "no reason given");
    fflush(stderr);
    DDS_Security_Exception_reset(ex);
  }
  return true;
}

static DDS_Security_boolean create_participant(dds_security_access_control* instance,
                                               const DDS_Security_PermissionsHandle permissions,
                                               const DDS_Security_DomainId domain_id,
                                               const DDS_Security_Qos* qos,
                                               DDS_Security_SecurityException* ex) {
  char what[32];
  snprintf(what, sizeof what, "in domain %u", (unsigned)domain_id);
  return allowed("participant", what,
                 stock_create_participant(instance, permissions, domain_id, qos, ex), ex);
}

static DDS_Security_boolean create_topic(dds_security_access_control* instance,
                                         const DDS_Security_PermissionsHandle permissions,
                                         const DDS_Security_DomainId domain_id,
                                         const DDS_Security_char* topic_name,
                                         const DDS_Security_Qos* qos,
                                         DDS_Security_SecurityException* ex) {
  return allowed("topic", topic_name,
                 stock_create_topic(instance, permissions, domain_id, topic_name, qos, ex), ex);
}

static DDS_Security_boolean create_datawriter(
    dds_security_access_control* instance, const DDS_Security_PermissionsHandle permissions,
    const DDS_Security_DomainId domain_id, const DDS_Security_char* topic_name,
    const DDS_Security_Qos* qos, const DDS_Security_PartitionQosPolicy* partition,
    const DDS_Security_DataTags* data_tag, DDS_Security_SecurityException* ex) {
  return allowed("writer", topic_name,
                 stock_create_datawriter(instance, permissions, domain_id, topic_name, qos,
                                         partition, data_tag, ex),
                 ex);
}

static DDS_Security_boolean create_datareader(
    dds_security_access_control* instance, const DDS_Security_PermissionsHandle permissions,
    const DDS_Security_DomainId domain_id, const DDS_Security_char* topic_name,
    const DDS_Security_Qos* qos, const DDS_Security_PartitionQosPolicy* partition,
    const DDS_Security_DataTags* data_tag, DDS_Security_SecurityException* ex) {
  return allowed("reader", topic_name,
                 stock_create_datareader(instance, permissions, domain_id, topic_name, qos,
                                         partition, data_tag, ex),
                 ex);
}

static DDS_Security_boolean register_instance(dds_security_access_control* instance,
                                              const DDS_Security_PermissionsHandle permissions,
                                              const DDS_Security_Entity* writer,
                                              const DDS_Security_DynamicData* key,
                                              DDS_Security_SecurityException* ex) {
  return allowed("instance registration", "",
                 stock_register(instance, permissions, writer, key, ex), ex);
}

static DDS_Security_boolean dispose_instance(dds_security_access_control* instance,
                                             const DDS_Security_PermissionsHandle permissions,
                                             const DDS_Security_Entity* writer,
                                             const DDS_Security_DynamicData key,
                                             DDS_Security_SecurityException* ex) {
  return allowed("instance disposal", "", stock_dispose(instance, permissions, writer, key, ex),
                 ex);
}

// dlopen counts references: the library is opened once per instance (Cyclone makes one per
// participant) and closed after that instance is finalized, so it stays while any lives.
static void* stock_library;
static plugin_finalize stock_finalize;

int init_permissive_access_control(const char* argument, void** context, struct ddsi_domaingv* gv) {
  void* library = dlopen(TCF_STOCK_AC_LIBRARY, RTLD_NOW | RTLD_LOCAL);
  if (library == NULL) {
    fprintf(stderr, "permissive_ac: %s\n", dlerror());
    return -1;
  }
  plugin_init init = (plugin_init)dlsym(library, "init_access_control");
  plugin_finalize finalize = (plugin_finalize)dlsym(library, "finalize_access_control");
  void* stock = NULL;
  if (init == NULL || finalize == NULL || init(argument, &stock, gv) != 0 || stock == NULL) {
    fprintf(stderr, "permissive_ac: the stock plugin %s did not start\n", TCF_STOCK_AC_LIBRARY);
    dlclose(library);
    return -1;
  }
  stock_library = library;
  stock_finalize = finalize;
  // Cyclone calls through the table it is given: the stock instance itself, patched (the
  // stock functions cast it to their own larger struct, so it cannot be a copy).
  dds_security_access_control* table = stock;
  stock_create_participant = table->check_create_participant;
  stock_create_topic = table->check_create_topic;
  stock_create_datawriter = table->check_create_datawriter;
  stock_create_datareader = table->check_create_datareader;
  stock_register = table->check_local_datawriter_register_instance;
  stock_dispose = table->check_local_datawriter_dispose_instance;
  table->check_create_participant = create_participant;
  table->check_create_topic = create_topic;
  table->check_create_datawriter = create_datawriter;
  table->check_create_datareader = create_datareader;
  table->check_local_datawriter_register_instance = register_instance;
  table->check_local_datawriter_dispose_instance = dispose_instance;
  fprintf(stderr, "permissive_ac: local access checks off, the rest is %s\n", TCF_STOCK_AC_LIBRARY);
  *context = stock;
  return 0;
}

int finalize_permissive_access_control(void* context) {
  const int code = stock_finalize(context);
  dlclose(stock_library);
  return code;
}
