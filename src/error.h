/* error.h: an error message that travels up to the caller. */
#ifndef AVANIM_ERROR_H
#define AVANIM_ERROR_H

#define AVERR_MAX 1024

/*
 * One error message, filled by the function that failed and printed by
 * main as "avanim: COMMAND: MESSAGE". Messages name the file and the
 * problem ("data.csv: line 4: 59 fields, expected 60") and carry no
 * trailing newline.
 */
struct averr {
	char msg[AVERR_MAX];
};

/* Set the message (printf format) and return -1, so a failing function can
 * "return averr_set(err, ...)". A NULL err is allowed and ignored. */
int averr_set(struct averr *err, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));

/* Put "PREFIX: " in front of the message already in err; returns -1. */
int averr_prefix(struct averr *err, const char *prefix);

#endif
