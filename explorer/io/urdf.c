/* explorer/io/urdf.c: a robot arm from its URDF (urdf.h). libxml2 parses the file into a tree; this file
 * reads links and joints from it, checks the tree, finds the chain and merges the links that move together;
 * physics/robot_mass.c does the frame and inertia arithmetic. */
#include "explorer/io/urdf.h"

#include <ctype.h>
#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>

#include <libxml/parser.h>
#include <libxml/tree.h>

#include "base/error.h"

/* Joint positions may pass a limit by this much [rad or m] (limits written with rounded digits). */
#define LIMIT_TOLERANCE 1e-9

typedef enum { J_FIXED, J_REVOLUTE, J_CONTINUOUS, J_PRISMATIC, J_FLOATING, J_PLANAR } joint_type;

static const char *const JOINT_TYPES[] = {"fixed", "revolute", "continuous", "prismatic", "floating", "planar"};

typedef struct {
  xmlChar *name;
  long line;
  int has_inertial;
  phys_rigid_body body; /* in the link frame */
  int parent;           /* the joint whose child it is, -1 for a root */
  int body_index;       /* memo: -2 unknown; -1 the fixed base; k >= 1 moves with chain joint k */
  int frame_known;      /* memo of frame */
  phys_frame frame;     /* this link's frame in its body's frame */
} link_rec;

typedef struct {
  xmlChar *name;
  long line;
  joint_type type;
  int parent, child; /* link indices */
  phys_frame origin;
  double axis[3];
  int has_lower, has_upper;
  double lower, upper;
  int mimic;
  int chain; /* 1..n on the chain from base to tool, else 0 */
} joint_rec;

typedef struct {
  const char *file;
  char *msg;
  size_t size;
  link_rec *links;
  int link_count;
  joint_rec *joints;
  int joint_count;
  int base, tool;
  int chain[PHYS_ARM_MAX_JOINTS + 1]; /* joint indices of the chain, base to tool */
  int chain_count;
} urdf_reader;

/* Writes "FILE:LINE: text" into the reader's message; returns status. */
static urdf_status fail(urdf_reader *r, long line, urdf_status status, const char *fmt, ...) ERR_PRINTF_LIKE(4, 5);
static urdf_status fail(urdf_reader *r, long line, urdf_status status, const char *fmt, ...) {
  char text[512];
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(text, sizeof text, fmt, ap);
  va_end(ap);
  return err_set(r->msg, r->size, status, "%s:%ld: %s", r->file, line, text);
}

static int is_element(const xmlNode *n, const char *name) {
  return n->type == XML_ELEMENT_NODE && xmlStrcmp(n->name, (const xmlChar *)name) == 0;
}

/* The only child element `name` of n in *out (NULL when none); more than one is an error. */
static urdf_status only_child(urdf_reader *r, const xmlNode *n, const char *what, const char *name,
                              const xmlNode **out) {
  *out = NULL;
  for (const xmlNode *c = n->children; c; c = c->next)
    if (is_element(c, name)) {
      if (*out) return fail(r, xmlGetLineNo(c), URDF_ERR_INVALID, "%s has more than one <%s>", what, name);
      *out = c;
    }
  return URDF_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* Numbers                                                                                          */

/* Length of the decimal number at s, read into *x; 0 when strtod reads none or reads more than digits,
 * signs, a point and an exponent (hex, "inf", "nan"). */
static size_t number_length(const char *s, double *x) {
  char *end = NULL;
  errno = 0;
  *x = strtod(s, &end);
  size_t n = (size_t)(end - s);
  return n > 0 && strspn(s, "0123456789+-.eE") >= n ? n : 0;
}

/* Why the token at s is not a number, for a message. */
static const char *not_a_number(const char *s, size_t length) {
  if (strchr(s, '$')) return "a xacro expression: expand the file first (xacro robot.urdf.xacro > robot.urdf)";
  if (strncasecmp(s, "nan", 3) == 0 || strncasecmp(s, "inf", 3) == 0) return "not a finite number";
  if (isalpha((unsigned char)s[length]))
    return length ? "a number with a unit: URDF values are plain SI numbers (m, rad, kg, kg m^2) without units"
                  : "a word or unit where a number belongs: URDF values are plain SI numbers without units";
  return "not a number";
}

/* Reads `count` whitespace-separated finite numbers of attribute `attr` of n into out. A missing attribute
 * gives `fallback` (NULL: an error). `what` names the element for messages. */
static urdf_status get_numbers(urdf_reader *r, const xmlNode *n, const char *what, const char *attr, int count,
                               const double *fallback, double *out) {
  xmlChar *value = xmlGetProp(n, (const xmlChar *)attr);
  long line = xmlGetLineNo(n);
  if (!value) {
    if (fallback) {
      memcpy(out, fallback, (size_t)count * sizeof *out);
      return URDF_OK;
    }
    return fail(r, line, URDF_ERR_INVALID, "%s: <%s> has no %s=\"...\"", what, (const char *)n->name, attr);
  }
  const char *p = (const char *)value;
  urdf_status st = URDF_OK;
  int i = 0;
  for (; st == URDF_OK; i++) {
    while (isspace((unsigned char)*p)) p++;
    if (!*p) break;
    double x;
    size_t length = number_length(p, &x);
    if (!length || (p[length] && !isspace((unsigned char)p[length])))
      st = fail(r, line, URDF_ERR_INVALID, "%s: %s=\"%.60s\": %s", what, attr, (const char *)value,
                not_a_number(p, length));
    else if (!isfinite(x) || errno == ERANGE)
      st = fail(r, line, URDF_ERR_INVALID, "%s: %s=\"%.60s\": a value out of range", what, attr, (const char *)value);
    else if (i < count)
      out[i] = x;
    p += length;
  }
  if (st == URDF_OK && i != count)
    st = fail(r, line, URDF_ERR_INVALID, "%s: %s=\"%.60s\" must give %d number%s, not %d", what, attr,
              (const char *)value, count, count == 1 ? "" : "s", i);
  xmlFree(value);
  return st;
}

/* An <origin xyz rpy> child of n (absent: the identity) as a frame. */
static urdf_status get_origin(urdf_reader *r, const xmlNode *n, const char *what, phys_frame *frame) {
  static const double zero[3] = {0, 0, 0};
  const xmlNode *origin;
  double xyz[3], rpy[3];
  urdf_status st = only_child(r, n, what, "origin", &origin);
  if (st != URDF_OK) return st;
  phys_frame_identity(frame);
  if (!origin) return URDF_OK;
  if ((st = get_numbers(r, origin, what, "xyz", 3, zero, xyz)) != URDF_OK) return st;
  if ((st = get_numbers(r, origin, what, "rpy", 3, zero, rpy)) != URDF_OK) return st;
  phys_frame_from_xyz_rpy(xyz, rpy, frame);
  return URDF_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* Links and joints                                                                                 */

/* The name="..." of element n (non-empty), its line, and `what` it is called in messages ("link 'base'"). */
static urdf_status get_name(urdf_reader *r, const xmlNode *n, const char *kind, xmlChar **out, long *line,
                            char *what, size_t what_size) {
  *out = xmlGetProp(n, (const xmlChar *)"name");
  *line = xmlGetLineNo(n);
  if (!*out || !**out) return fail(r, *line, URDF_ERR_INVALID, "a <%s> without a name", kind);
  snprintf(what, what_size, "%s '%.80s'", kind, (const char *)*out);
  return URDF_OK;
}

static int find_link(const urdf_reader *r, const xmlChar *name) {
  for (int i = 0; name && i < r->link_count; i++)
    if (xmlStrcmp(r->links[i].name, name) == 0) return i;
  return -1;
}

/* Reads <inertial> of a link into l->body (link frame): origin, mass > 0, a rigid body's tensor. */
static urdf_status read_inertial(urdf_reader *r, const xmlNode *n, link_rec *l, const char *what) {
  const xmlNode *mass, *inertia;
  urdf_status st;
  phys_frame frame;
  phys_rigid_body part = {0};
  if ((st = get_origin(r, n, what, &frame)) != URDF_OK) return st;
  if ((st = only_child(r, n, what, "mass", &mass)) != URDF_OK) return st;
  if ((st = only_child(r, n, what, "inertia", &inertia)) != URDF_OK) return st;
  if (!mass) return fail(r, xmlGetLineNo(n), URDF_ERR_INVALID, "%s: <inertial> has no <mass>", what);
  if (!inertia) return fail(r, xmlGetLineNo(n), URDF_ERR_INVALID, "%s: <inertial> has no <inertia>", what);
  if ((st = get_numbers(r, mass, what, "value", 1, NULL, &part.mass)) != URDF_OK) return st;
  if (!(part.mass > 0))
    return fail(r, xmlGetLineNo(mass), URDF_ERR_INVALID,
                "%s: mass %g kg must be > 0 (a massless frame has no <inertial>)", what, part.mass);
  static const char *const keys[6] = {"ixx", "iyy", "izz", "ixy", "ixz", "iyz"};
  for (int k = 0; k < 6; k++)
    if ((st = get_numbers(r, inertia, what, keys[k], 1, NULL, &part.inertia[k])) != URDF_OK) return st;
  if (!phys_inertia_is_physical(part.inertia))
    return fail(r, xmlGetLineNo(inertia), URDF_ERR_INVALID,
                "%s: the inertia tensor is not a rigid body's: it must be positive semi-definite with principal "
                "moments obeying the triangle inequality", what);
  l->has_inertial = 1;
  phys_rigid_body_add(&l->body, &part, &frame);
  return URDF_OK;
}

static urdf_status read_link(urdf_reader *r, const xmlNode *n, int index) {
  link_rec *l = &r->links[index];
  char what[URDF_NAME_SIZE + 16];
  urdf_status st = get_name(r, n, "link", &l->name, &l->line, what, sizeof what);
  if (st != URDF_OK) return st;
  l->parent = -1;
  l->body_index = -2;
  for (int k = 0; k < index; k++)
    if (xmlStrcmp(r->links[k].name, l->name) == 0)
      return fail(r, l->line, URDF_ERR_INVALID, "%s is defined twice (line %ld)", what, r->links[k].line);
  const xmlNode *inertial;
  if ((st = only_child(r, n, what, "inertial", &inertial)) != URDF_OK) return st;
  return inertial ? read_inertial(r, inertial, l, what) : URDF_OK;
}

/* The link of <parent link=".."> or <child link=".."> of joint n. */
static urdf_status joint_link(urdf_reader *r, const xmlNode *n, const char *what, const char *role, int *out) {
  const xmlNode *e;
  urdf_status st = only_child(r, n, what, role, &e);
  if (st != URDF_OK) return st;
  if (!e) return fail(r, xmlGetLineNo(n), URDF_ERR_INVALID, "%s has no <%s link=\"...\"/>", what, role);
  xmlChar *name = xmlGetProp(e, (const xmlChar *)"link");
  *out = find_link(r, name);
  if (*out < 0)
    st = fail(r, xmlGetLineNo(e), URDF_ERR_CHAIN, "%s: %s link '%.80s' is not defined", what, role,
              name ? (const char *)name : "");
  xmlFree(name);
  return st;
}

static urdf_status joint_type_of(urdf_reader *r, const xmlNode *n, const char *what, joint_rec *j) {
  xmlChar *type = xmlGetProp(n, (const xmlChar *)"type");
  urdf_status st = URDF_OK;
  int found = -1;
  for (int k = 0; type && k < (int)(sizeof JOINT_TYPES / sizeof *JOINT_TYPES); k++)
    if (xmlStrcmp(type, (const xmlChar *)JOINT_TYPES[k]) == 0) found = k;
  if (found < 0)
    st = fail(r, xmlGetLineNo(n), URDF_ERR_INVALID,
              "%s: type '%.40s' is not a URDF joint type (revolute, continuous, prismatic, fixed, floating, planar)",
              what, type ? (const char *)type : "");
  j->type = (joint_type)found;
  xmlFree(type);
  return st;
}

/* Reads <axis> (default 1 0 0, as URDF says), <limit> and whether there is a <mimic>. */
static urdf_status read_motion(urdf_reader *r, const xmlNode *n, const char *what, joint_rec *j) {
  static const double x_axis[3] = {1, 0, 0};
  const xmlNode *axis, *limit, *mimic;
  urdf_status st;
  if ((st = only_child(r, n, what, "axis", &axis)) != URDF_OK) return st;
  if ((st = only_child(r, n, what, "limit", &limit)) != URDF_OK) return st;
  if ((st = only_child(r, n, what, "mimic", &mimic)) != URDF_OK) return st;
  j->mimic = mimic != NULL;
  memcpy(j->axis, x_axis, sizeof j->axis);
  if (axis && (st = get_numbers(r, axis, what, "xyz", 3, x_axis, j->axis)) != URDF_OK) return st;
  if (j->type != J_FIXED && !(fabs(j->axis[0]) + fabs(j->axis[1]) + fabs(j->axis[2]) > 0))
    return fail(r, xmlGetLineNo(axis), URDF_ERR_INVALID, "%s: the axis is the zero vector", what);
  if (!limit || j->type == J_CONTINUOUS) return URDF_OK;
  j->has_lower = xmlHasProp(limit, (const xmlChar *)"lower") != NULL;
  j->has_upper = xmlHasProp(limit, (const xmlChar *)"upper") != NULL;
  if (j->has_lower && (st = get_numbers(r, limit, what, "lower", 1, NULL, &j->lower)) != URDF_OK) return st;
  if (j->has_upper && (st = get_numbers(r, limit, what, "upper", 1, NULL, &j->upper)) != URDF_OK) return st;
  if (j->has_lower && j->has_upper && j->lower > j->upper)
    return fail(r, xmlGetLineNo(limit), URDF_ERR_INVALID, "%s: limit lower %g > upper %g", what, j->lower, j->upper);
  return URDF_OK;
}

static urdf_status read_joint(urdf_reader *r, const xmlNode *n, int index) {
  joint_rec *j = &r->joints[index];
  char what[URDF_NAME_SIZE + 16];
  urdf_status st = get_name(r, n, "joint", &j->name, &j->line, what, sizeof what);
  if (st != URDF_OK) return st;
  for (int k = 0; k < index; k++)
    if (xmlStrcmp(r->joints[k].name, j->name) == 0)
      return fail(r, j->line, URDF_ERR_INVALID, "%s is defined twice (line %ld)", what, r->joints[k].line);
  if ((st = joint_type_of(r, n, what, j)) != URDF_OK) return st;
  if ((st = joint_link(r, n, what, "parent", &j->parent)) != URDF_OK) return st;
  if ((st = joint_link(r, n, what, "child", &j->child)) != URDF_OK) return st;
  if ((st = get_origin(r, n, what, &j->origin)) != URDF_OK) return st;
  if ((st = read_motion(r, n, what, j)) != URDF_OK) return st;
  link_rec *child = &r->links[j->child];
  if (child->parent >= 0)
    return fail(r, j->line, URDF_ERR_CHAIN,
                "link '%.80s' is the child of joints '%.80s' and '%.80s': a closed chain, which URDF (a tree) "
                "cannot describe and this reader does not support", (const char *)child->name,
                (const char *)r->joints[child->parent].name, (const char *)j->name);
  child->parent = index;
  return URDF_OK;
}

/* Reads every <link>, then every <joint>, of the <robot> root. */
static urdf_status read_elements(urdf_reader *r, const xmlNode *root) {
  int links = 0, joints = 0;
  for (const xmlNode *c = root->children; c; c = c->next) links += is_element(c, "link"), joints += is_element(c, "joint");
  if (links > URDF_MAX_ELEMENTS || joints > URDF_MAX_ELEMENTS)
    return fail(r, xmlGetLineNo(root), URDF_ERR_INVALID, "more than %d links or joints", URDF_MAX_ELEMENTS);
  if (links == 0) return fail(r, xmlGetLineNo(root), URDF_ERR_INVALID, "the <robot> has no <link>");
  r->links = calloc((size_t)links, sizeof *r->links);
  r->joints = calloc((size_t)(joints ? joints : 1), sizeof *r->joints);
  if (!r->links || !r->joints) return fail(r, 0, URDF_ERR_NOMEM, "out of memory");
  urdf_status st = URDF_OK;
  for (const xmlNode *c = root->children; c && st == URDF_OK; c = c->next)
    if (is_element(c, "link")) st = read_link(r, c, r->link_count++);
  for (const xmlNode *c = root->children; c && st == URDF_OK; c = c->next)
    if (is_element(c, "joint")) st = read_joint(r, c, r->joint_count++);
  return st;
}

/* ------------------------------------------------------------------------------------------------ */
/* The tree and the chain                                                                           */

/* Rejects joints in a loop: following parents from any link must reach a root within link_count steps. */
static urdf_status check_no_loop(urdf_reader *r) {
  for (int i = 0; i < r->link_count; i++) {
    int link = i, steps = 0;
    while (r->links[link].parent >= 0 && steps <= r->link_count) link = r->joints[r->links[link].parent].parent, steps++;
    if (steps > r->link_count)
      return fail(r, r->links[i].line, URDF_ERR_CHAIN,
                  "the joints above link '%.80s' form a loop (a closed chain, which URDF cannot describe)",
                  (const char *)r->links[i].name);
  }
  return URDF_OK;
}

static urdf_status find_named(urdf_reader *r, const char *name, const char *role, int *out) {
  if (!name || !*name) return fail(r, 0, URDF_ERR_CHAIN, "no %s link named", role);
  *out = find_link(r, (const xmlChar *)name);
  if (*out < 0)
    return fail(r, 0, URDF_ERR_CHAIN, "no link '%.80s' (the %s link) among its %d links", name, role, r->link_count);
  return URDF_OK;
}

/* Whether joint j is supported as a chain joint; a message when not. */
static urdf_status check_chain_joint(urdf_reader *r, const joint_rec *j) {
  if (j->type == J_FLOATING || j->type == J_PLANAR)
    return fail(r, j->line, URDF_ERR_UNSUPPORTED,
                "joint '%.80s': %s joints are not supported between the base and tool links (only revolute, "
                "continuous, prismatic and fixed)", (const char *)j->name, JOINT_TYPES[j->type]);
  if (j->mimic && j->type != J_FIXED)
    return fail(r, j->line, URDF_ERR_UNSUPPORTED,
                "joint '%.80s': <mimic> joints are not supported between the base and tool links", (const char *)j->name);
  return URDF_OK;
}

/* Finds the movable joints from base to tool (r->chain, base first) and numbers them in joint_rec.chain. */
static urdf_status find_chain(urdf_reader *r, const urdf_options *o) {
  urdf_status st;
  if ((st = find_named(r, o->base_link, "base", &r->base)) != URDF_OK) return st;
  if ((st = find_named(r, o->tool_link, "tool", &r->tool)) != URDF_OK) return st;
  int path[URDF_MAX_ELEMENTS], length = 0, link = r->tool;
  while (link != r->base && r->links[link].parent >= 0) {
    path[length++] = r->links[link].parent;
    link = r->joints[r->links[link].parent].parent;
  }
  if (link != r->base)
    return fail(r, r->links[r->tool].line, URDF_ERR_CHAIN,
                "tool link '%.80s' is not below base link '%.80s' (following its parents leads to '%.80s')",
                o->tool_link, o->base_link, (const char *)r->links[link].name);
  r->chain_count = 0;
  for (int k = length - 1; k >= 0; k--) {
    joint_rec *j = &r->joints[path[k]];
    if ((st = check_chain_joint(r, j)) != URDF_OK) return st;
    if (j->type == J_FIXED) continue;
    if (r->chain_count == PHYS_ARM_MAX_JOINTS)
      return fail(r, j->line, URDF_ERR_UNSUPPORTED, "more than %d movable joints between '%.80s' and '%.80s'",
                  PHYS_ARM_MAX_JOINTS, o->base_link, o->tool_link);
    r->chain[r->chain_count++] = path[k];
    j->chain = r->chain_count;
  }
  if (r->chain_count == 0)
    return fail(r, r->links[r->tool].line, URDF_ERR_CHAIN, "no movable joint between base link '%.80s' and tool link '%.80s'",
                o->base_link, o->tool_link);
  return URDF_OK;
}

/* The moving link (1..n) a link belongs to, or -1 for the fixed base and what is not below it. */
static int body_of(urdf_reader *r, int link) {
  link_rec *l = &r->links[link];
  if (l->body_index != -2) return l->body_index;
  if (link == r->base) return l->body_index = -1;
  int j = l->parent;
  /* the fixed base: above or beside the base (no base on the way up), or reached without a chain joint */
  l->body_index = j < 0 ? -1 : r->joints[j].chain ? r->joints[j].chain : body_of(r, r->joints[j].parent);
  return l->body_index;
}

/* A link's frame in its body's frame (its moving link's, or the base link's). */
static const phys_frame *frame_of(urdf_reader *r, int link) {
  link_rec *l = &r->links[link];
  if (!l->frame_known) {
    const joint_rec *j = l->parent >= 0 ? &r->joints[l->parent] : NULL;
    if (link == r->base || !j || j->chain) phys_frame_identity(&l->frame);
    else phys_frame_compose(frame_of(r, j->parent), &j->origin, &l->frame);
    l->frame_known = 1;
  }
  return &l->frame;
}

/* Merges every link into its moving body; rejects joints that cannot be held rigid inside one. */
static urdf_status merge_bodies(urdf_reader *r, phys_axis_joint *axes, urdf_robot *out) {
  for (int i = 0; i < r->link_count; i++) {
    int body = body_of(r, i);
    if (body < 0) continue;
    const joint_rec *j = &r->joints[r->links[i].parent];
    if (!j->chain && (j->type == J_FLOATING || j->type == J_PLANAR))
      return fail(r, j->line, URDF_ERR_UNSUPPORTED,
                  "joint '%.80s': a %s joint cannot be held rigid in the moving link it hangs from (not supported)",
                  (const char *)j->name, JOINT_TYPES[j->type]);
    if (!j->chain) out->merged_links += j->type == J_FIXED, out->locked_joints += j->type != J_FIXED;
    phys_rigid_body_add(&axes[body - 1].link, &r->links[i].body, frame_of(r, i));
  }
  for (int k = 0; k < r->chain_count; k++)
    if (!(axes[k].link.mass > 0))
      return fail(r, r->joints[r->chain[k]].line, URDF_ERR_INVALID,
                  "joint '%.80s' moves no mass: no link moving with it has an <inertial>",
                  (const char *)r->joints[r->chain[k]].name);
  return URDF_OK;
}

/* Builds the arm and the joints' descriptions from the chain. */
static urdf_status build_arm(urdf_reader *r, urdf_robot *out) {
  phys_axis_joint axes[PHYS_ARM_MAX_JOINTS];
  memset(axes, 0, sizeof axes);
  urdf_status st = merge_bodies(r, axes, out);
  if (st != URDF_OK) return st;
  for (int k = 0; k < r->chain_count; k++) {
    const joint_rec *j = &r->joints[r->chain[k]];
    urdf_joint *info = &out->joints[k];
    axes[k].kind = j->type == J_PRISMATIC ? PHYS_JOINT_PRISMATIC : PHYS_JOINT_REVOLUTE;
    phys_frame_compose(frame_of(r, j->parent), &j->origin, &axes[k].origin);
    memcpy(axes[k].axis, j->axis, sizeof j->axis);
    snprintf(info->name, sizeof info->name, "%s", (const char *)j->name);
    info->kind = axes[k].kind;
    info->lower = j->has_lower ? j->lower : -INFINITY;
    info->upper = j->has_upper ? j->upper : INFINITY;
    info->limited = j->has_lower || j->has_upper;
    out->moving_mass += axes[k].link.mass;
  }
  char why[256];
  if (phys_arm_from_axes(axes, r->chain_count, frame_of(r, r->tool), &out->arm, why, sizeof why) != PHYS_OK ||
      phys_arm_check(&out->arm, why, sizeof why) != PHYS_OK)
    return fail(r, 0, URDF_ERR_INVALID, "the chain from '%.80s' to '%.80s': %s", (const char *)r->links[r->base].name,
                (const char *)r->links[r->tool].name, why);
  return URDF_OK;
}

/* ------------------------------------------------------------------------------------------------ */
/* Reading                                                                                          */

urdf_options urdf_options_default(void) { return (urdf_options){NULL, NULL, URDF_MAX_BYTES}; }

/* Parses the bytes with libxml2 (no network, no messages on stderr: the first error becomes msg). */
static urdf_status parse_xml(urdf_reader *r, const char *data, size_t size, xmlDoc **doc) {
  xmlInitParser();
  xmlParserCtxt *ctxt = xmlNewParserCtxt();
  if (!ctxt) return fail(r, 0, URDF_ERR_NOMEM, "out of memory");
  *doc = xmlCtxtReadMemory(ctxt, data, (int)size, r->file, NULL,
                           XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING | XML_PARSE_BIG_LINES);
  urdf_status st = URDF_OK;
  if (!*doc) {
    const xmlError *e = xmlCtxtGetLastError(ctxt);
    char text[200] = "no document";
    if (e && e->message) snprintf(text, sizeof text, "%s", e->message);
    text[strcspn(text, "\n")] = '\0';
    st = fail(r, e ? e->line : 0, URDF_ERR_XML, "not a URDF: not well-formed XML (%s)", text);
  }
  xmlFreeParserCtxt(ctxt);
  return st;
}

urdf_status urdf_read_memory(const char *data, size_t size, const char *name, const urdf_options *options,
                             urdf_robot *robot, char *msg, size_t msg_size) {
  urdf_reader r = {.file = name ? name : "(urdf)", .msg = msg, .size = msg_size};
  urdf_options o = options ? *options : urdf_options_default();
  size_t max = o.max_bytes ? o.max_bytes : URDF_MAX_BYTES;
  memset(robot, 0, sizeof *robot);
  if (size > max || size > INT_MAX) return fail(&r, 0, URDF_ERR_OPEN, "larger than %zu bytes: not a robot description", max);
  xmlDoc *doc = NULL;
  urdf_status st = parse_xml(&r, data, size, &doc);
  if (st != URDF_OK) return st;
  const xmlNode *root = xmlDocGetRootElement(doc);
  if (!root || !is_element(root, "robot"))
    st = fail(&r, root ? xmlGetLineNo(root) : 0, URDF_ERR_XML, "not a URDF: the root element is <%.40s>, not <robot>",
              root ? (const char *)root->name : "");
  if (st == URDF_OK) st = read_elements(&r, root);
  if (st == URDF_OK) st = check_no_loop(&r);
  if (st == URDF_OK) st = find_chain(&r, &o);
  if (st == URDF_OK) st = build_arm(&r, robot);
  if (st == URDF_OK) {
    xmlChar *robot_name = xmlGetProp(root, (const xmlChar *)"name");
    snprintf(robot->name, sizeof robot->name, "%s", robot_name ? (const char *)robot_name : "");
    xmlFree(robot_name);
    robot->link_count = r.link_count;
  }
  for (int i = 0; i < r.link_count; i++) xmlFree(r.links[i].name);
  for (int i = 0; i < r.joint_count; i++) xmlFree(r.joints[i].name);
  free(r.links);
  free(r.joints);
  xmlFreeDoc(doc);
  if (st != URDF_OK) memset(robot, 0, sizeof *robot);
  return st;
}

/* Reads all of f, at most max bytes, into *data (malloc'd) and *size; 1 when there is more, -1 on an error. */
static int read_all(FILE *f, size_t max, char **data, size_t *size) {
  size_t capacity = 0, n = 0;
  char *buffer = NULL;
  for (;;) {
    if (n == capacity) {
      size_t grown = capacity ? 2 * capacity : (size_t)1 << 16;
      if (grown > max + 1) grown = max + 1;
      if (grown <= capacity) break; /* max + 1 bytes read: too large */
      char *p = realloc(buffer, grown);
      if (!p) return free(buffer), -1;
      buffer = p, capacity = grown;
    }
    size_t got = fread(buffer + n, 1, capacity - n, f);
    n += got;
    if (got == 0) break;
  }
  *data = buffer, *size = n;
  return n > max ? 1 : 0;
}

urdf_status urdf_read_file(const char *path, const urdf_options *options, urdf_robot *robot, char *msg,
                           size_t msg_size) {
  urdf_reader r = {.file = path, .msg = msg, .size = msg_size};
  size_t max = options && options->max_bytes ? options->max_bytes : URDF_MAX_BYTES;
  memset(robot, 0, sizeof *robot);
  struct stat info;
  if (stat(path, &info) != 0) return fail(&r, 0, URDF_ERR_OPEN, "cannot open: %s", strerror(errno));
  if (!S_ISREG(info.st_mode)) /* a FIFO or device could block or never end */
    return fail(&r, 0, URDF_ERR_OPEN, "not a regular file");
  FILE *f = fopen(path, "rb");
  if (!f) return fail(&r, 0, URDF_ERR_OPEN, "cannot open: %s", strerror(errno));
  char *data = NULL;
  size_t n = 0;
  int more = read_all(f, max, &data, &n), error = ferror(f);
  fclose(f);
  urdf_status st;
  if (more < 0) st = fail(&r, 0, URDF_ERR_NOMEM, "out of memory");
  else if (error) st = fail(&r, 0, URDF_ERR_OPEN, "cannot read the file");
  else if (more) st = fail(&r, 0, URDF_ERR_OPEN, "larger than %zu bytes: not a robot description", max);
  else st = urdf_read_memory(data ? data : "", n, path, options, robot, msg, msg_size);
  free(data);
  return st;
}

int urdf_outside_limits(const urdf_robot *robot, const double *q) {
  for (int i = 0; i < robot->arm.joint_count; i++) {
    const urdf_joint *j = &robot->joints[i];
    if (!(q[i] >= j->lower - LIMIT_TOLERANCE && q[i] <= j->upper + LIMIT_TOLERANCE)) return i;
  }
  return -1;
}
