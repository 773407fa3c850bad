// PCL's EuclideanClusterExtraction; one of the few files that include PCL headers.
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>

#include "stack/perception/euclidean_clustering.h"

namespace sws::perception {

std::vector<Cluster> EuclideanClustersPcl(const Points3& points, const ClusteringConfig& config) {
  if (points.empty()) return {};
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->resize(points.size());
  for (size_t i = 0; i < points.size(); ++i) (*cloud)[i] = pcl::PointXYZ(points[i].x(), points[i].y(), points[i].z());
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(cloud);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
  extraction.setClusterTolerance(config.tolerance_m);
  extraction.setMinClusterSize(config.min_points);
  extraction.setMaxClusterSize(config.max_points);
  extraction.setSearchMethod(tree);
  extraction.setInputCloud(cloud);
  std::vector<pcl::PointIndices> found;
  extraction.extract(found);
  std::vector<Cluster> clusters;
  clusters.reserve(found.size());
  for (const pcl::PointIndices& f : found) {
    Cluster c(f.indices.begin(), f.indices.end());
    std::sort(c.begin(), c.end());
    clusters.push_back(std::move(c));
  }
  std::sort(clusters.begin(), clusters.end(), [](const Cluster& a, const Cluster& b) { return a.front() < b.front(); });
  return clusters;
}

}  // namespace sws::perception
