/* flow.h: finding the hand by its motion (Sec. 4.2.1) and following it while it is centred (Sec. 4.2.2).
 *
 * Three components and one pure function:
 *
 *   amb_grey_from_rgb     the grey image the flow works on, from the Kinect colour image.
 *   amb_block_flow        block-matching optical flow (Jain & Jain 1981): the previous frame is cut into
 *                         8x8 blocks; each block's best match in the new frame within +-radius pixels, by
 *                         sum of absolute differences (SAD), is its motion. Optional sub-pixel refinement.
 *   amb_wave              wave detection (Eq. 4.1-4.5): an episode of per-block motion, correlated with
 *                         delayed copies of the sine passed through the wrist; the largest connected set
 *                         of blocks whose x and y motion both match is the hand.
 *   amb_template_tracker  zero-mean normalised cross-correlation of a (masked) template, to find the hand
 *                         again after each small exploratory move of Algorithm 1.
 *
 * Every component follows amb.h's memory rules: sized by its configuration, laid out in caller memory,
 * no allocation afterwards.
 */
#ifndef AMB_FLOW_H
#define AMB_FLOW_H

#include "amb/core.h"

#ifdef __cplusplus
extern "C" {
#endif

/* A grey (8-bit) image, a view of caller memory. */
typedef struct amb_grey_image {
    const uint8_t *pixels; /* row-major */
    int32_t width, height;
    int32_t stride; /* bytes between the starts of two rows */
} amb_grey_image;

/* An axis-aligned box of pixels: columns [x, x + width), rows [y, y + height). */
typedef struct amb_pixel_box {
    int32_t x, y, width, height;
} amb_pixel_box;

/* ---- grey: luma of the colour image ---------------------------------------------------------- */

/* grey = (77 R + 150 G + 29 B + 128) >> 8 (ITU-R BT.601 weights in 8-bit fixed point) for every pixel of an
 * RGB888 image of width x height (rgb_stride, grey_stride: bytes between rows). */
int amb_grey_from_rgb(const uint8_t *rgb, int32_t width, int32_t height, int32_t rgb_stride, uint8_t *grey,
                      int32_t grey_stride);

/* ---- block_flow: block-matching optical flow (Sec. 4.2.1) ------------------------------------ */

/* Which implementation of the SAD search runs. Every kernel gives the same integer results. */
typedef enum amb_flow_kernel {
    AMB_FLOW_KERNEL_AUTO = 0,   /* the fastest this CPU supports */
    AMB_FLOW_KERNEL_SCALAR = 1, /* the reference */
    AMB_FLOW_KERNEL_SSE2 = 2,   /* psadbw, x86-64 */
    AMB_FLOW_KERNEL_AVX2 = 3,   /* mpsadbw, x86-64 CPUs with AVX2 */
    AMB_FLOW_KERNEL_NEON = 4    /* vabd and vpadal, aarch64 and ARMv7 CPUs with NEON */
} amb_flow_kernel;

/* Sub-pixel refinement of the SAD minimum, separately in x and y from the costs at -1, 0, +1. */
typedef enum amb_flow_subpixel {
    AMB_FLOW_SUBPIXEL_NONE = 0,
    AMB_FLOW_SUBPIXEL_PARABOLA = 1,   /* the vertex of the parabola through the three costs */
    AMB_FLOW_SUBPIXEL_EQUIANGULAR = 2 /* the crossing of two lines of equal and opposite slope (a V) */
} amb_flow_subpixel;

/* 1 when the kernel can run on this CPU (AUTO and SCALAR always can). */
int amb_flow_kernel_available(amb_flow_kernel kernel);
/* "scalar", "sse2", "avx2", "neon" ("auto" for AUTO, "unknown" otherwise). */
const char *amb_flow_kernel_name(amb_flow_kernel kernel);

#define AMB_FLOW_BLOCK_SIZE 8  /* blocks are 8x8 pixels */
#define AMB_FLOW_MAX_RADIUS 32 /* the largest search radius a configuration may ask for */

typedef struct amb_block_flow_config {
    int32_t width, height;       /* of every frame; the blocks tile the top-left (width/8) x (height/8) */
    int32_t radius;              /* search window +-radius pixels in x and y, 1..AMB_FLOW_MAX_RADIUS (8) */
    amb_flow_kernel kernel;      /* AMB_FLOW_KERNEL_AUTO unless comparing kernels */
    amb_flow_subpixel subpixel;  /* AMB_FLOW_SUBPIXEL_NONE for integer motion only */
    int32_t still_margin;        /* a block stays at (0, 0) unless its least SAD is at least this much
                                    below its SAD there: camera noise alone does not move a flat block.
                                    0 takes the least SAD as it is; 64 asks for a grey level per pixel.
                                    Sub-pixel refinement, too, needs the cost to rise by this much one
                                    pixel away on one side */
    int32_t normalise_brightness; /* 1: every frame is scaled to the mean grey level of the first frame
                                     since init or restart before matching, so that a global change of the
                                     light (flicker) does not move blocks; 0: frames as given */
} amb_block_flow_config;

/* The motion of one block from the previous frame to the latest. */
typedef struct amb_block_motion {
    float dx, dy;                 /* pixels; the integer displacement below, refined when subpixel is enabled */
    int16_t search_dx, search_dy; /* the candidate with the least SAD (ties go to the smallest
                                     dx^2 + dy^2, then the smallest dy, then the smallest dx), or (0, 0)
                                     where that is not still_margin better */
    uint16_t sad;                 /* its sum of absolute differences over the 64 pixels */
} amb_block_motion;

typedef struct amb_block_flow amb_block_flow;

int amb_block_flow_check_config(const amb_block_flow_config *config, char *text, size_t text_bytes);
size_t amb_block_flow_bytes_required(const amb_block_flow_config *config);
int amb_block_flow_init(void *memory, size_t bytes, const amb_block_flow_config *config, amb_block_flow **out);
const char *amb_block_flow_last_error(const amb_block_flow *flow);

/* Takes the next frame (copied in; the view may be reused at once). From the second frame on, computes
 * the motion of every block of the previous frame into this one. */
int amb_block_flow_push(amb_block_flow *flow, const amb_grey_image *frame);
/* Forgets the previous frame: the next push starts a new sequence. */
void amb_block_flow_restart(amb_block_flow *flow);
/* 1 once two frames have been pushed since init or the last restart. */
int amb_block_flow_has_motion(const amb_block_flow *flow);
int32_t amb_block_flow_blocks_x(const amb_block_flow *flow);
int32_t amb_block_flow_blocks_y(const amb_block_flow *flow);
/* The kernel that runs (never AUTO). */
amb_flow_kernel amb_block_flow_kernel(const amb_block_flow *flow);
/* blocks_x * blocks_y motions, row-major by block (block (i, j) covers pixels [8i, 8i+8) x [8j, 8j+8)).
 * Valid for the life of the handle; the contents change with every push. */
const amb_block_motion *amb_block_flow_motions(const amb_block_flow *flow);

/* ---- wave: finding the hand by its wave (Eq. 4.1-4.5) ---------------------------------------- */

typedef struct amb_wave_config {
    int32_t blocks_x, blocks_y; /* the block grid of the flow */
    int32_t block_size_px;      /* pixels per block side, for the boxes (AMB_FLOW_BLOCK_SIZE) */
    int32_t max_frames;         /* capacity of an episode in motion frames */
    int32_t max_delays;         /* the most delays a detection may try */
    double lambda_hand;         /* correlation both components must reach (the thesis: 0.52) */
    int32_t smoothing_frames;   /* 0 or 1: each block's motion as measured; an odd n >= 3: its running mean
                                   over n frames first (fewer at the ends of the episode). The wave is
                                   one frequency and the matching noise is spread over all of them: a mean
                                   over a sixth of the period keeps 95% of the wave and a fifth of the
                                   noise's power. At most 31 */
} amb_wave_config;

/* The sine that was passed through the wrist (Eq. 4.1): sin(2 pi f (t - start)) for start <= t <=
 * start + cycles / f, and 0 (the wrist held still) outside. Its delayed copies are
 * sin(2 pi f (t - start - tau_k)) over the same interval: each delay is a phase shift. */
typedef struct amb_wave_signal {
    double frequency_hz;
    double start_time_s;
    double cycles;      /* > 0 */
    int32_t delays;     /* delays tried: tau_k = k / (f delays), k = 0 .. delays-1, spanning one period */
} amb_wave_signal;

/* One connected set of matching blocks (8-connected). */
typedef struct amb_wave_component {
    int32_t blocks;     /* how many blocks */
    amb_pixel_box box;  /* the bounding box of its blocks, pixels */
    double mean_ncc;    /* mean over its blocks of min(best ncc x, best ncc y) */
} amb_wave_component;

typedef struct amb_wave_detection {
    int32_t matched_blocks;  /* blocks whose best correlation reached lambda_hand for x and for y */
    int32_t components;      /* connected sets among them; 0 when nothing matched */
} amb_wave_detection;

typedef struct amb_wave amb_wave;

int amb_wave_check_config(const amb_wave_config *config, char *text, size_t text_bytes);
size_t amb_wave_bytes_required(const amb_wave_config *config);
int amb_wave_init(void *memory, size_t bytes, const amb_wave_config *config, amb_wave **out);
const char *amb_wave_last_error(const amb_wave *wave);

/* Starts a detection episode: forgets the motion recorded so far. */
void amb_wave_begin(amb_wave *wave);
/* Appends one frame of motion (blocks_x * blocks_y, row-major) that took place at time_s (the midpoint of
 * the two frames' times). The motion is kept to 1/256 pixel, so each component must be finite and within
 * 127.99 px (AMB_E_INVALID_ARGUMENT otherwise). AMB_E_CAPACITY after max_frames; the episode is unchanged
 * by a refused frame. */
int amb_wave_add_motion(amb_wave *wave, const amb_block_motion *motions, int32_t count, double time_s);
int32_t amb_wave_frames(const amb_wave *wave);

/* Correlates every block's x and y motion (after the running mean of smoothing_frames) with the delayed
 * signal (Eq. 4.5), marks the blocks that match, and labels their connected sets, the largest first.
 * Needs at least 3 frames. */
int amb_wave_detect(amb_wave *wave, const amb_wave_signal *signal, amb_wave_detection *detection);
/* The component of rank `index` (0: the largest; equal sizes keep the order of their first block). */
int amb_wave_component_at(const amb_wave *wave, int32_t index, amb_wave_component *component);
/* Per block (row-major) after a detection: the best correlation over the delays of x and y motion
 * (0 for a block that did not move), the delay index reaching it, and the component label (0: not
 * matched, k: the component of rank k - 1). */
const float *amb_wave_ncc_x(const amb_wave *wave);
const float *amb_wave_ncc_y(const amb_wave *wave);
const int32_t *amb_wave_best_delay_x(const amb_wave *wave);
const int32_t *amb_wave_best_delay_y(const amb_wave *wave);
const int32_t *amb_wave_labels(const amb_wave *wave);
/* The correlation of one block's x and y motion (smoothed as in detection) against each delay of signal
 * (Fig. 4.2), into
 * ncc_x[signal->delays] and ncc_y[signal->delays]. */
int amb_wave_ncc_curve(amb_wave *wave, const amb_wave_signal *signal, int32_t block, float *ncc_x, float *ncc_y);

/* ---- template_tracker: the hand found again after a move (Sec. 4.2.2) ------------------------ */

typedef struct amb_template_tracker_config {
    int32_t width, height;            /* of the images searched */
    int32_t max_template_pixels;      /* capacity: template width * height */
    int32_t search_radius;            /* offsets tried: +-search_radius pixels in x and y around the guess */
    double min_score;                 /* a best zero-mean NCC below this is AMB_E_LOST (e.g. 0.5) */
} amb_template_tracker_config;

typedef struct amb_template_match {
    double x, y;        /* the template's top-left corner in the image, pixels, refined to sub-pixel */
    double score;       /* zero-mean NCC at the best integer offset, in [-1, 1] */
} amb_template_match;

typedef struct amb_template_tracker amb_template_tracker;

int amb_template_tracker_check_config(const amb_template_tracker_config *config, char *text, size_t text_bytes);
size_t amb_template_tracker_bytes_required(const amb_template_tracker_config *config);
int amb_template_tracker_init(void *memory, size_t bytes, const amb_template_tracker_config *config,
                              amb_template_tracker **out);
const char *amb_template_tracker_last_error(const amb_template_tracker *tracker);

/* Cuts the template out of image at box. mask (box.width x box.height bytes, row stride mask_stride) marks
 * with non-zero the pixels that belong to the target; NULL uses the whole box. AMB_E_CAPACITY for a box
 * larger than max_template_pixels; AMB_E_INVALID_ARGUMENT for a box outside the image or a template
 * without contrast. */
int amb_template_tracker_set(amb_template_tracker *tracker, const amb_grey_image *image, amb_pixel_box box,
                             const uint8_t *mask, int32_t mask_stride);
/* Searches image for the template around top-left corner (guess_x, guess_y): the offset of the highest
 * zero-mean NCC, refined by a parabola through its neighbours. Offsets whose template would leave the
 * image are not tried. AMB_E_LOST when the best score is below min_score (match still filled in). */
int amb_template_tracker_find(amb_template_tracker *tracker, const amb_grey_image *image, int32_t guess_x,
                              int32_t guess_y, amb_template_match *match);

#ifdef __cplusplus
}
#endif

#endif /* AMB_FLOW_H */
