/* facedetect.cpp: avanim-facedetect, the face in a photo by OpenCV's
 * cascade detector, as a program of its own: OpenCV (and the BLAS and
 * threads it brings) is loaded only when a face is to be found, never
 * by avanim itself.
 *
 * avanim-facedetect CASCADE WIDTH HEIGHT reads WIDTH x HEIGHT gray bytes
 * (row after row) on standard input and writes one line: "face X Y W H"
 * (the largest frontal face, 0-based pixels) or "none"; on failure a
 * message on standard error and exit status 1. */
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

static int
fail(const char *what)
{
	std::fprintf(stderr, "%s\n", what);
	return 1;
}

/* The whole number arg from 1 to 16384 into *out. */
static bool
side(const char *arg, int *out)
{
	char *end;
	long v;

	errno = 0;
	v = std::strtol(arg, &end, 10);
	if (errno != 0 || end == arg || *end != '\0' || v < 1 || v > 16384)
		return false;
	*out = (int)v;
	return true;
}

int
main(int argc, char **argv)
{
	int width, height;

	if (argc != 4 || !side(argv[2], &width) || !side(argv[3], &height))
		return fail("usage: avanim-facedetect CASCADE WIDTH HEIGHT "
		    "(gray bytes on standard input)");
	try {
		std::vector<unsigned char> px((size_t)width * height);
		size_t got = std::fread(px.data(), 1, px.size(), stdin);
		cv::CascadeClassifier detector;
		std::vector<cv::Rect> faces;
		cv::Mat eq;
		int least = (width < height ? width : height) / 12;
		size_t best = 0;

		if (got != px.size())
			return fail("the picture on standard input is short");
		if (!detector.load(argv[1])) {
			std::fprintf(stderr, "%s: cannot read the face "
			    "detector's cascade (install the Debian package "
			    "opencv-data)\n", argv[1]);
			return 1;
		}
		cv::Mat img(height, width, CV_8UC1, px.data());
		least = least > 24 ? least : 24;
		cv::equalizeHist(img, eq);
		detector.detectMultiScale(eq, faces, 1.1, 3, 0,
		    cv::Size(least, least));
		if (faces.empty()) {
			std::printf("none\n");
			return std::fflush(stdout) == 0 ? 0 : 1;
		}
		for (size_t k = 1; k < faces.size(); k++)
			if (faces[k].area() > faces[best].area())
				best = k;
		std::printf("face %d %d %d %d\n", faces[best].x, faces[best].y,
		    faces[best].width, faces[best].height);
		return std::fflush(stdout) == 0 ? 0 : 1;
	} catch (const std::exception &e) {
		std::fprintf(stderr, "face detection failed: %s\n", e.what());
	} catch (...) {
		std::fprintf(stderr, "face detection failed\n");
	}
	return 1;
}
