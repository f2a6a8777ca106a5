/* explorer/io/json.c: JSON numbers (explorer/io/json.h). */
#include "explorer/io/json.h"

#include <math.h>

void json_number(cJSON *object, const char *key, double x) {
  if (isfinite(x)) cJSON_AddNumberToObject(object, key, x);
  else cJSON_AddNullToObject(object, key);
}
