// warp-opencv.cpp: OpenCV's per-triangle warp of the frames bench-warp
// warps, in C++: the peer avanim's warp is measured against, without
// Python between the two.
//
//   warp-opencv IMAGE MESH VERTS.csv [SECONDS]
//       IMAGE the neutral image, MESH the mesh file (1-based vertices),
//       VERTS each frame's deformed vertices (x1,y1,x2,y2,... 0-based
//       pixels, as bench-warp writes them). Warps the frames in order,
//       cycling, until SECONDS (default 3) of CPU time have passed, and
//       prints "peer opencv-c++ FPS" (frames per CPU second).
//
// Each triangle: the inverse affine map of its bounding box (clipped to
// the image) to the neutral image, cv::warpAffine of the box with
// bilinear sampling, and the box's pixels inside the triangle
// (cv::fillConvexPoly of a mask) copied into the frame.
#include <time.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

static double
cpu_now()
{
	struct timespec ts;

	clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
	return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static bool
read_mesh(const char *path, std::vector<cv::Point2f> &xy,
    std::vector<cv::Vec3i> &tri)
{
	std::ifstream in(path);
	int n, nt;

	if (!(in >> n) || n < 3)
		return false;
	xy.resize((size_t)n);
	for (int k = 0; k < n; k++) {
		double x, y;

		if (!(in >> x >> y))
			return false;
		xy[(size_t)k] = cv::Point2f((float)(x - 1), (float)(y - 1));
	}
	if (!(in >> nt) || nt < 1)
		return false;
	tri.resize((size_t)nt);
	for (int k = 0; k < nt; k++) {
		int a, b, c;

		if (!(in >> a >> b >> c) || a < 1 || b < 1 || c < 1 ||
		    a > n || b > n || c > n)
			return false;
		tri[(size_t)k] = cv::Vec3i(a - 1, b - 1, c - 1);
	}
	return true;
}

static bool
read_verts(const char *path, size_t nv,
    std::vector<std::vector<cv::Point2f>> &frames)
{
	std::ifstream in(path);
	std::string line;

	while (std::getline(in, line)) {
		std::vector<cv::Point2f> v;
		std::stringstream ss(line);
		std::string a, b;

		while (std::getline(ss, a, ',') && std::getline(ss, b, ','))
			v.emplace_back(std::stof(a), std::stof(b));
		if (v.size() != nv)
			return false;
		frames.push_back(v);
	}
	return !frames.empty();
}

static void
warp_frame(const cv::Mat &img, const std::vector<cv::Point2f> &src,
    const std::vector<cv::Vec3i> &tri, const std::vector<cv::Point2f> &dst,
    cv::Mat &out)
{
	img.copyTo(out);
	for (const cv::Vec3i &t : tri) {
		cv::Point2f d[3] = { dst[(size_t)t[0]], dst[(size_t)t[1]],
		    dst[(size_t)t[2]] };
		cv::Point2f s[3] = { src[(size_t)t[0]], src[(size_t)t[1]],
		    src[(size_t)t[2]] };
		std::vector<cv::Point2f> dv(d, d + 3);
		cv::Rect box = cv::boundingRect(dv) &
		    cv::Rect(0, 0, img.cols, img.rows);

		if (box.width <= 0 || box.height <= 0)
			continue;
		cv::Point2f off((float)box.x, (float)box.y), dl[3];
		cv::Point pts[3];
		for (int k = 0; k < 3; k++) {
			dl[k] = d[k] - off;
			pts[k] = cv::Point(cvRound(dl[k].x), cvRound(dl[k].y));
		}
		// The inverse map: from the box's pixels to the neutral image.
		cv::Mat m = cv::getAffineTransform(dl, s), patch;
		cv::warpAffine(img, patch, m, box.size(),
		    cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
		    cv::BORDER_REPLICATE);
		cv::Mat mask = cv::Mat::zeros(box.size(), CV_8U);
		cv::fillConvexPoly(mask, pts, 3, cv::Scalar(1));
		patch.copyTo(out(box), mask);
	}
}

int
main(int argc, char **argv)
{
	std::vector<cv::Point2f> src;
	std::vector<cv::Vec3i> tri;
	std::vector<std::vector<cv::Point2f>> frames;
	double budget = argc > 4 ? std::atof(argv[4]) : 3.0, t0, t;
	size_t done = 0;
	cv::Mat out;

	if (argc < 4) {
		std::fprintf(stderr, "usage: warp-opencv IMAGE MESH VERTS.csv "
		    "[SECONDS]\n");
		return 2;
	}
	cv::setNumThreads(1);
	cv::Mat img = cv::imread(argv[1], cv::IMREAD_UNCHANGED);
	if (img.empty() || !read_mesh(argv[2], src, tri) ||
	    !read_verts(argv[3], src.size(), frames)) {
		std::fprintf(stderr, "warp-opencv: cannot read the image, the "
		    "mesh or the vertices\n");
		return 1;
	}
	t0 = cpu_now();
	do {
		warp_frame(img, src, tri, frames[done % frames.size()], out);
		done++;
		t = cpu_now() - t0;
	} while (t < budget || done < 3);
	std::printf("peer opencv-c++ %.1f\n", (double)done / t);
	return 0;
}
