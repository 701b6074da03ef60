/* facedetect.cpp: the face in a photo, by OpenCV's cascade detector; the
 * only C++ in avanim, behind a C interface. */
#include "config.h"

#include "facedetect.h"

#include <cstdio>
#include <exception>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

int
facedetect_gray(const unsigned char *gray, int width, int height,
    const char *cascade, int box[4], char *msg, size_t msgsize)
{
	try {
		cv::CascadeClassifier detector;
		std::vector<cv::Rect> faces;
		/* The image is only read: OpenCV's header takes a non-const
		 * pointer but copies nothing. */
		cv::Mat img(height, width, CV_8UC1,
		    const_cast<unsigned char *>(gray));
		cv::Mat eq;
		int side = width < height ? width : height;
		int min = side / 12 > 24 ? side / 12 : 24;
		size_t best = 0;

		if (!detector.load(cascade)) {
			std::snprintf(msg, msgsize, "%s: cannot read the face "
			    "detector's cascade (install the Debian package "
			    "opencv-data)", cascade);
			return -1;
		}
		cv::equalizeHist(img, eq);
		detector.detectMultiScale(eq, faces, 1.1, 3, 0,
		    cv::Size(min, min));
		if (faces.empty())
			return 0;
		for (size_t k = 1; k < faces.size(); k++)
			if (faces[k].area() > faces[best].area())
				best = k;
		box[0] = faces[best].x;
		box[1] = faces[best].y;
		box[2] = faces[best].width;
		box[3] = faces[best].height;
		return 1;
	} catch (const std::exception &e) {
		std::snprintf(msg, msgsize, "face detection failed: %s",
		    e.what());
	} catch (...) {
		std::snprintf(msg, msgsize, "face detection failed");
	}
	return -1;
}
