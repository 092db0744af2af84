/* cyclone_reader: reads FAIS topics with Eclipse Cyclone DDS, another DDS implementation, to show
 * that our writers are readable by standard DDS tools (issue 5: Fast DDS 2.9 writers must not
 * announce XTypes TypeInformation, which Cyclone 0.10 rejects, toolchain.md G13). Its types come
 * from our own IDL through Cyclone's idlc; it matches our topics by name and type name only.
 *
 *   cyclone_reader DOMAIN score|map_info COUNT TIMEOUT_S
 *
 * Prints one line per sample and exits 0 after COUNT samples, 1 at the timeout, 2 on bad usage.
 * The network set-up (loopback only, no multicast, peers 127.0.0.1) comes from CYCLONEDDS_URI,
 * which the test sets.
 *
 *   cyclone_reader DOMAIN several COUNT TIMEOUT_S
 *
 * is a foreign participant on a running team's domain (issue 24): four readers in one participant,
 * kernel/score RELIABLE VOLATILE and BEST_EFFORT VOLATILE, gis/building RELIABLE TRANSIENT_LOCAL and
 * BEST_EFFORT VOLATILE. It prints each reliable score as a line (with "reader": "score_reliable"),
 * then one line per reader with its sample count and the writers it matched, and exits 0 after
 * COUNT reliable scores; stopped (SIGTERM) or at the timeout it prints the counts too, so a test
 * that gives up on it learns whether it ever matched our writers. */
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dds/dds.h"
#include "gis.h"
#include "kernel.h"

/* Prints one score sample as a JSON line; `reader` names the reader when not NULL. */
static void print_score(const fais_msg_Score* s, const char* reader) {
  if (reader != NULL) printf("{\"reader\": \"%s\", ", reader);
  else printf("{");
  printf("\"cycle\": %u, \"sender\": \"%s\", \"building_damage_score\": %.6f, \"burnt_ratio\": %.6f, \"buildings_on_fire\": %u}\n",
         s->header.cycle, s->header.sender, s->building_damage_score, s->burnt_ratio, s->buildings_on_fire);
  fflush(stdout);
}

/* A reader of `topic` with the given reliability and durability (KEEP_ALL when volatile and
 * reliable, else KEEP_LAST 1), attached to `waitset`. */
static dds_entity_t make_reader(dds_entity_t participant, dds_entity_t topic, dds_entity_t waitset, int reliable, int transient_local) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT, DDS_SECS(1));
  if (transient_local) dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
  if (reliable && !transient_local) dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  else dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  const dds_entity_t reader = dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (reader >= 0) {
    dds_set_status_mask(reader, DDS_DATA_AVAILABLE_STATUS);
    dds_waitset_attach(waitset, reader, reader);
  }
  return reader;
}

static volatile sig_atomic_t stop_requested = 0;
static void on_stop(int signal_number) {
  (void)signal_number;
  stop_requested = 1;
}

/* The several-readers mode: see the top of the file. */
static int several(dds_entity_t participant, int count, dds_time_t deadline) {
  const dds_entity_t score_topic = dds_create_topic(participant, &fais_msg_Score_desc, "kernel/score", NULL, NULL);
  const dds_entity_t building_topic = dds_create_topic(participant, &fais_msg_Building_desc, "gis/building", NULL, NULL);
  const dds_entity_t waitset = dds_create_waitset(participant);
  if (score_topic < 0 || building_topic < 0 || waitset < 0) {
    fprintf(stderr, "cyclone_reader: cannot create the topics\n");
    return 1;
  }
  const char* names[4] = {"score_reliable", "score_best_effort", "building_transient_local", "building_best_effort"};
  const dds_entity_t readers[4] = {make_reader(participant, score_topic, waitset, 1, 0), make_reader(participant, score_topic, waitset, 0, 0),
                                   make_reader(participant, building_topic, waitset, 1, 1),
                                   make_reader(participant, building_topic, waitset, 0, 0)};
  int got[4] = {0, 0, 0, 0};
  for (int i = 0; i < 4; ++i) {
    if (readers[i] < 0) {
      fprintf(stderr, "cyclone_reader: cannot create reader %s\n", names[i]);
      return 1;
    }
  }
  signal(SIGTERM, on_stop);
  while (got[0] < count && dds_time() < deadline && !stop_requested) {
    int any = 0;
    for (int i = 0; i < 4; ++i) {
      void* samples[1] = {NULL};
      dds_sample_info_t infos[1];
      const dds_return_t n = dds_take(readers[i], samples, infos, 1, 1);
      if (n <= 0) continue;
      any = 1;
      if (infos[0].valid_data) {
        ++got[i];
        if (i == 0) print_score(samples[0], names[0]);
      }
      dds_return_loan(readers[i], samples, n);
    }
    /* A tenth of a second at most: a stop request is seen soon. */
    const dds_time_t soon = dds_time() + DDS_MSECS(100);
    if (!any) dds_waitset_wait_until(waitset, NULL, 0, soon < deadline ? soon : deadline);
  }
  for (int i = 0; i < 4; ++i) {
    dds_subscription_matched_status_t matched;
    if (dds_get_subscription_matched_status(readers[i], &matched) != DDS_RETCODE_OK) matched.total_count = 0;
    printf("{\"reader\": \"%s\", \"samples\": %d, \"writers_matched\": %u}\n", names[i], got[i], matched.total_count);
  }
  fflush(stdout);
  if (got[0] < count) {
    fprintf(stderr, "cyclone_reader: %d of %d reliable kernel/score samples before the timeout\n", got[0], count);
    return 1;
  }
  return 0;
}
int main(int argc, char** argv) {
  if (argc != 5 || (strcmp(argv[2], "score") != 0 && strcmp(argv[2], "map_info") != 0 && strcmp(argv[2], "several") != 0)) {
    fprintf(stderr, "usage: cyclone_reader DOMAIN score|map_info|several COUNT TIMEOUT_S\n");
    return 2;
  }
  const dds_domainid_t domain = (dds_domainid_t)atoi(argv[1]);
  const int score = strcmp(argv[2], "score") == 0;
  const int count = atoi(argv[3]);
  const dds_time_t deadline = dds_time() + DDS_SECS(atoi(argv[4]));

  const dds_entity_t participant = dds_create_participant(domain, NULL, NULL);
  if (participant < 0) {
    fprintf(stderr, "cyclone_reader: cannot create a participant: %s\n", dds_strretcode(-participant));
    return 1;
  }
  if (strcmp(argv[2], "several") == 0) {
    const int rc = several(participant, count, deadline);
    dds_delete(participant);
    return rc;
  }
  const dds_entity_t topic = score ? dds_create_topic(participant, &fais_msg_Score_desc, "kernel/score", NULL, NULL)
                                   : dds_create_topic(participant, &fais_msg_MapInfo_desc, "gis/map_info", NULL, NULL);
  /* The writers' QoS (idl/README.md): kernel/score is RELIABLE VOLATILE KEEP_ALL, gis/map_info
   * RELIABLE TRANSIENT_LOCAL KEEP_LAST 1 (a late joiner gets the current value). */
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
  if (score) {
    dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  } else {
    dds_qset_durability(qos, DDS_DURABILITY_TRANSIENT_LOCAL);
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, 1);
  }
  const dds_entity_t reader = dds_create_reader(participant, topic, qos, NULL);
  dds_delete_qos(qos);
  if (topic < 0 || reader < 0) {
    fprintf(stderr, "cyclone_reader: cannot create the reader\n");
    return 1;
  }

  /* Block until data arrives or the deadline: a waitset on the reader's data-available status. */
  const dds_entity_t waitset = dds_create_waitset(participant);
  dds_set_status_mask(reader, DDS_DATA_AVAILABLE_STATUS);
  dds_waitset_attach(waitset, reader, reader);
  int got = 0;
  while (got < count && dds_time() < deadline) {
    void* samples[1] = {NULL};
    dds_sample_info_t infos[1];
    const dds_return_t n = dds_take(reader, samples, infos, 1, 1);
    if (n > 0 && infos[0].valid_data) {
      if (score) {
        print_score(samples[0], NULL);
      } else {
        const fais_msg_MapInfo* m = samples[0];
        printf("{\"name\": \"%s\", \"sender\": \"%s\", \"max_id\": %d, \"seed\": %llu}\n", m->name, m->header.sender, m->max_id,
               (unsigned long long)m->seed);
      }
      fflush(stdout);
      ++got;
    }
    if (n > 0) dds_return_loan(reader, samples, n);
    if (n <= 0) dds_waitset_wait_until(waitset, NULL, 0, deadline);
  }
  dds_delete(participant);
  if (got < count) {
    fprintf(stderr, "cyclone_reader: %d of %d samples of %s before the timeout\n", got, count, argv[2]);
    return 1;
  }
  return 0;
}
