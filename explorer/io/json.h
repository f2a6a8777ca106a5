/* explorer/io/json.h: JSON values as the program writes them (cJSON objects). */
#ifndef EXPLORER_JSON_H
#define EXPLORER_JSON_H

#include <cjson/cJSON.h>

/* Adds `key`: x to a JSON object, or null when x is NaN or infinite (JSON has neither). */
void json_number(cJSON *object, const char *key, double x);

#endif
